#!/usr/bin/env python3
"""Regenerate every binding's raw layer from the public headers, or check it.

    /usr/bin/python3 bindings/generate/generate.py           # write the files
    /usr/bin/python3 bindings/generate/generate.py --check   # exit 1 if one is stale

Each emitter module beside this file turns the model of c_api_model.py (or,
for Rust, the headers through bindgen) into files under bindings/; this
script writes them, or with --check compares them with what is committed and
names every file that differs. Adding a C function then needs no
hand-written mirror: run this, and the Python, Rust and Julia raw layers have it.
"""
import argparse
import difflib
import importlib
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import c_api_model  # noqa: E402

ROOT = c_api_model.ROOT
# One module per language; each has outputs(model) -> {path relative to ROOT: text}.
EMITTERS = ["emit_layout", "emit_python", "emit_rust", "emit_julia"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare with the committed files; write nothing")
    parser.add_argument("--only", action="append", default=[], help="run just these emitters (repeatable)")
    args = parser.parse_args()
    model = c_api_model.build()
    stale = []
    for name in EMITTERS:
        if args.only and name not in args.only:
            continue
        for rel, text in importlib.import_module(name).outputs(model).items():
            path = ROOT / rel
            old = path.read_text() if path.exists() else None
            if old == text:
                continue
            if args.check:
                stale.append(rel)
                diff = difflib.unified_diff((old or "").splitlines(True), text.splitlines(True),
                                            f"{rel} (committed)", f"{rel} (from the headers)", n=1)
                sys.stdout.writelines(list(diff)[:40])
            else:
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(text)
                print(f"wrote {rel}")
    if stale:
        print(f"\n{len(stale)} generated file(s) are stale: {', '.join(stale)}\n"
              f"run: /usr/bin/python3 bindings/generate/generate.py", file=sys.stderr)
        return 1
    if args.check:
        print("generated bindings are up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
