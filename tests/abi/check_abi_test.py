#!/usr/bin/env python3
"""How check_abi.py classifies abidiff's reports: an output struct that grew
at its end, reached through a callback's argument, is allowed; a field
inserted inside a released struct, a member whose type changed and a
removed function are not."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_abi import problems  # noqa: E402

HEAD = """Functions changes summary: 0 Removed, 1 Changed (18 filtered out), 1 Added functions
Variables changes summary: 0 Removed, 0 Changed, 0 Added variable

1 function with some indirect sub-type change:

  [C] 'function pidail_status pidail_agglomerative_def_init(pidail_agglomerative_def*, size_t)' at cluster_api.cpp:42:1 has some indirect sub-type changes:
    parameter 1 of type 'pidail_agglomerative_def*' has sub-type changes:
      in pointed to type 'typedef pidail_agglomerative_def' at cluster.h:84:1:
        underlying type 'struct pidail_agglomerative_def' at cluster.h:66:1 changed:
          type size hasn't changed
          1 data member change:
            type of 'pidail_progress_fn progress' changed:
              underlying type 'typedef int32_t (const pidail_progress*, void*)*' changed:
                in pointed to type 'function type typedef int32_t (const pidail_progress*, void*)':
                  parameter 1 of type 'const pidail_progress*' has sub-type changes:
                    in pointed to type 'const pidail_progress':
                      in unqualified underlying type 'typedef pidail_progress' at base.h:85:1:
                        underlying type 'struct pidail_progress' at base.h:67:1 changed:
"""

APPENDED = HEAD + """                          type size changed from 448 to 512 (in bits)
                          1 data member insertion:
                            'const pidail_policy* policy', at offset 448 (in bits) at base.h:84:1
"""

INSERTED = HEAD + """                          type size changed from 448 to 512 (in bits)
                          1 data member insertion:
                            'const pidail_policy* policy', at offset 128 (in bits) at base.h:70:1
"""

RETYPED = HEAD + """                          type size hasn't changed
                          1 data member change:
                            type of 'int64_t done' changed:
                              typedef name changed from int64_t to double at stdint.h:27:1
"""

REMOVED = "Functions changes summary: 1 Removed, 0 Changed, 0 Added function\n"


def main():
    failures = []
    if problems(APPENDED):
        failures.append(f"an appended field was refused: {problems(APPENDED)}")
    for name, report in (("inserted", INSERTED), ("retyped", RETYPED), ("removed", REMOVED)):
        if not problems(report):
            failures.append(f"a {name} member or function passed")
    for f in failures:
        print("FAIL: " + f)
    print(f"{4 - len(failures)} of 4 classifications right")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
