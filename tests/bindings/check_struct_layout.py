"""Checks that the struct_layout helper covers the public headers.

The bindings' layout tests trust struct_layout's list of structs and fields.
This check keeps that list honest: every struct the headers define, and each
of its fields in order, must appear in the helper's output, and nothing else.

    check_struct_layout.py --layout build/.../struct_layout
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import c_api  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layout", required=True, help="the struct_layout program")
    args = parser.parse_args()

    declared = c_api.structs()
    sizes, fields = c_api.struct_layout(args.layout)
    problems = []
    for name in sorted(set(declared) - set(sizes)):
        problems.append(f"struct {name} is in the headers but struct_layout.c does not print it")
    for name in sorted(set(sizes) - set(declared)):
        problems.append(f"struct_layout.c prints {name}, which no header defines")
    for name, members in sorted(declared.items()):
        if name not in sizes:
            continue
        header_order = [field for _, field in members]
        printed = sorted((offset, field) for (struct, field), (offset, _) in fields.items() if struct == name)
        printed_order = [field for _, field in printed]
        if printed_order != header_order:
            problems.append(f"{name}: headers declare {header_order}, struct_layout.c prints {printed_order}")
    for problem in problems:
        print("check_struct_layout:", problem)
    if problems:
        return 1
    print(f"check_struct_layout: {len(sizes)} structs, {len(fields)} fields, all as the headers declare")
    return 0


if __name__ == "__main__":
    sys.exit(main())
