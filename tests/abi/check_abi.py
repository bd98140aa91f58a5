#!/usr/bin/env python3
"""The ABI check: the shared library against the last release's ABI.

    check_abi.py BASELINE.xml LIBRARY HEADERS_DIR

Runs abidiff and accepts only what pidail's ABI rules allow within one
SONAME (docs/design.md, "Stability tiers"): new functions, and structs
that grew by fields appended after their old end (every def starts with
struct_size, so an older caller's smaller struct still reads right). A
removed function or variable, a changed signature, a moved or removed
field, or any change this script cannot classify fails, unless the
library's SONAME differs from the release's, which is how a release
announces a break.
"""
import re
import subprocess
import sys

# Lines of abidiff's report that only say where a change is, not what it is.
WHERE = [
    r"\[C\] '.*' (at \S+ )?has some indirect sub-type changes:",
    r"parameter \d+ of type '.*' has sub-type changes:",
    r"return type changed:",
    r"in pointed to type '.*'( at \S+)?:",
    r"in referenced type '.*'( at \S+)?:",
    r"in unqualified underlying type '.*'( at \S+)?:",
    r"underlying type '.*'( at \S+)? changed:",
    r"\d+ data member insertions?:",
    # A struct reached through a member (a callback's argument): its own
    # change is classified on the lines that follow.
    r"type size hasn't changed",
    r"\d+ data member changes?:",
    r"type of '.*' changed:",
    r"in pointed to type 'function type .*':",
]


def soname(text):
    m = re.search(r"Library soname: \[([^]]*)\]", text)
    return m.group(1) if m else ""


def problems(report):
    """What in `report` breaks the ABI within one SONAME (an empty list if nothing)."""
    found = []
    for kind in ("Functions", "Variables"):
        m = re.search(kind + r" changes summary: (\d+) Removed", report)
        if m and int(m.group(1)) > 0:
            found.append(f"{m.group(1)} {kind.lower()} removed")
    changed = report.split("sub-type change", 1)
    if len(changed) == 1:
        return found
    old_size = None
    for raw in report.splitlines():
        line = raw.strip()
        if not line or line.startswith("[A]") or "changes summary" in line or re.match(r"\d+ Added", line):
            continue
        if re.match(r"\d+ functions? with some indirect sub-type change", line):
            continue
        size = re.match(r"type size changed from (\d+) to (\d+) \(in bits\)", line)
        if size:
            old_size = int(size.group(1))
            if int(size.group(2)) < old_size:
                found.append(line)
            continue
        member = re.match(r"'.*', at offset (\d+) \(in bits\)", line)
        if member:
            if old_size is None or int(member.group(1)) < old_size:
                found.append("a field inserted inside a released struct: " + line)
            continue
        if any(re.match(p, line) for p in WHERE):
            continue
        found.append(line)
    return found


def main():
    baseline, library, headers = sys.argv[1:4]
    run = subprocess.run(
        ["abidiff", "--headers-dir2", headers, "--drop-private-types", "--exported-interfaces-only", baseline, library],
        capture_output=True, text=True)
    print(run.stdout + run.stderr)
    if run.returncode & 3:
        sys.exit(f"abidiff failed (status {run.returncode})")
    with open(baseline, encoding="utf-8") as f:
        released = re.search(r"soname='([^']*)'", f.read(4096)).group(1)
    current = soname(subprocess.run(["readelf", "-d", library], capture_output=True, text=True).stdout)
    bad = problems(run.stdout)
    if bad and current == released:
        print("incompatible with " + released + " without a new SONAME:")
        for b in bad:
            print("  " + b)
        sys.exit(1)
    print(("incompatible with " + released + ", announced by the SONAME " + current) if bad
          else "compatible with " + released + " (" + current + ")")


if __name__ == "__main__":
    main()
