"""The public C API as a model the binding generators read.

The headers are preprocessed by the system's C compiler against a tiny set of
stand-in libc headers (so only pidail's own declarations come out), parsed with
pycparser, and turned into plain data: functions, structs, enums, opaque
handles, callback typedefs and integer constants. Each generator turns that
model into its language's raw layer; none of them reads the headers itself.

Run alone, it prints a summary of what the headers declare.
"""
import os
import pathlib
import re
import subprocess
import sys
import tempfile

from pycparser import c_ast, c_generator, c_parser

ROOT = pathlib.Path(__file__).resolve().parents[2]
INCLUDE_DIR = ROOT / "include"
UMBRELLA = "pidail/pidail.h"

# The only libc names the public headers may use; every one maps to a fixed width.
_STAND_IN_HEADERS = {
    "stdbool.h": "typedef _Bool bool;\n#define true 1\n#define false 0\n",
    "stddef.h": "typedef unsigned long size_t;\n#define NULL ((void*)0)\n",
    "stdint.h": (
        "typedef signed char int8_t; typedef short int16_t; typedef int int32_t; typedef long int64_t;\n"
        "typedef unsigned char uint8_t; typedef unsigned short uint16_t; typedef unsigned int uint32_t;\n"
        "typedef unsigned long uint64_t;\n#define UINT64_MAX 18446744073709551615UL\n"
    ),
}
# Headers of the experimental tier (docs/design.md, "Stability"): what they
# declare may change in any minor release, and generated code says so.
EXPERIMENTAL_HEADERS = {"experiment.h"}
LIBC_TYPEDEFS = {"bool", "size_t", "int8_t", "int16_t", "int32_t", "int64_t",
                 "uint8_t", "uint16_t", "uint32_t", "uint64_t"}


class CType:
    """A C type, kept both as text and as structure.

    kind: "name" (base is a builtin, libc, enum, struct or typedef name),
    "pointer" (to `target`), "array" (`length` of `target`), "function"
    (a function pointer's signature: `ret` and `params`).
    """

    def __init__(self, kind, base=None, target=None, length=None, ret=None, params=None, const=False):
        self.kind, self.base, self.target, self.length = kind, base, target, length
        self.ret, self.params, self.const = ret, params or [], const

    def c(self, name=""):
        """The declaration of `name` with this type, in C."""
        if self.kind == "name":
            return " ".join(x for x in ("const" if self.const else "", self.base, name) if x)
        if self.kind == "pointer":
            inner = "*" + (" const" if self.const else "") + (" " + name if name and self.const else name)
            if self.target.kind in ("array", "function"):
                inner = "(" + inner + ")"
            return self.target.c(inner)
        if self.kind == "array":
            return self.target.c(f"{name}[{self.length}]")
        args = ", ".join(t.c(n) for n, t in self.params) or "void"
        return self.ret.c(f"{name}({args})")

    def __repr__(self):
        return self.c()


class Model:
    def __init__(self):
        self.functions = {}   # name -> (CType ret, [(param, CType)])
        self.structs = {}     # name -> [(field, CType)]  (complete structs only)
        self.opaque = []      # names of handle structs declared but never defined
        self.enums = {}       # name -> [(constant, value)]
        self.typedefs = {}    # name -> CType (aliases: pidail_status, callback types)
        self.constants = {}   # name -> int (integer #defines)
        self.strings = {}     # name -> str (string #defines)
        self.order = []       # ("struct"|"enum"|"opaque"|"typedef"|"function", name) in header order
        self.headers = {}     # declaration name -> header file name it comes from

    def experimental(self, name):
        """Whether `name` belongs to the experimental tier."""
        return self.headers.get(name) in EXPERIMENTAL_HEADERS


def _preprocess(extra_cflags=()):
    with tempfile.TemporaryDirectory() as fake:
        for name, text in _STAND_IN_HEADERS.items():
            pathlib.Path(fake, name).write_text(text)
        cc = os.environ.get("CC", "cc")
        # PIDAIL_EXPERIMENTAL: the bindings carry the experimental tier too,
        # marked as such by the header it comes from (EXPERIMENTAL_HEADERS).
        base = [cc, "-E", "-nostdinc", "-U__GNUC__", "-std=c99", "-DPIDAIL_EXPERIMENTAL", "-I", fake, "-I",
                str(INCLUDE_DIR), *extra_cflags]
        src = f'#include "{UMBRELLA}"\n'
        code = subprocess.run(base + ["-"], input=src, capture_output=True, text=True, check=True).stdout
        macros = subprocess.run(base + ["-dM", "-"], input=src, capture_output=True, text=True, check=True).stdout
        values = _macro_values(base, macros)
    return code, values


def _macro_values(base, macros):
    """The value of every PIDAIL_ object-like macro, as the C compiler folds it.

    Integer macros are printed by a tiny program compiled against the real
    headers, so expressions (the ABI version's) need no evaluator here.
    """
    values, integers = {}, []
    for m in re.finditer(r"^#define (PIDAIL_\w+) (.*)$", macros, re.M):
        name, body = m.group(1), m.group(2).strip()
        if name.endswith("_H") or name in ("PIDAIL_API", "PIDAIL_EXPERIMENTAL") or name.startswith("PIDAIL_EXTERN_C"):
            continue
        if re.fullmatch(r'"[^"]*"', body):
            values[name] = body[1:-1]
        else:
            integers.append(name)
    prints = "".join(
        f'  if (({n}) < 0) printf("{n} %lld\\n", (long long)({n}));\n'
        f'  else printf("{n} %llu\\n", (unsigned long long)({n}));\n' for n in integers)
    program = f'#include <stdio.h>\n#include "{UMBRELLA}"\nint main(void) {{\n{prints}  return 0;\n}}\n'
    cc = os.environ.get("CC", "cc")
    with tempfile.TemporaryDirectory() as tmp:
        src, exe = pathlib.Path(tmp, "macros.c"), pathlib.Path(tmp, "macros")
        src.write_text(program)
        subprocess.run([cc, "-std=c99", "-w", "-DPIDAIL_EXPERIMENTAL", "-I", str(INCLUDE_DIR), str(src), "-o", str(exe)],
                       check=True)
        out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        name, value = line.split()
        values[name] = int(value)
    return values


def _const_int(node):
    if isinstance(node, c_ast.Constant):
        return int(node.value.rstrip("uUlL"), 0)
    if isinstance(node, c_ast.UnaryOp) and node.op == "-":
        return -_const_int(node.expr)
    raise ValueError(f"unsupported constant expression {c_generator.CGenerator().visit(node)}")


def _ctype(node):
    if isinstance(node, c_ast.TypeDecl):
        const = "const" in node.quals
        t = node.type
        if isinstance(t, c_ast.IdentifierType):
            return CType("name", " ".join(t.names), const=const)
        if isinstance(t, c_ast.Struct):
            return CType("name", t.name, const=const)
        if isinstance(t, c_ast.Enum):
            return CType("name", t.name, const=const)
    if isinstance(node, c_ast.PtrDecl):
        return CType("pointer", target=_ctype(node.type), const="const" in node.quals)
    if isinstance(node, c_ast.ArrayDecl):
        return CType("array", target=_ctype(node.type), length=_const_int(node.dim))
    if isinstance(node, c_ast.FuncDecl):
        return CType("function", ret=_ctype(node.type), params=_params(node.args))
    raise ValueError(f"unsupported type node {type(node).__name__}")


def _params(args):
    if args is None:
        return []
    out = []
    for p in args.params:
        t = _ctype(p.type)
        if t.kind == "name" and t.base == "void" and p.name is None:
            continue
        out.append((p.name or "", t))
    return out


def build(extra_cflags=()):
    code, values = _preprocess(extra_cflags)
    # Remember which header each declaration came from, from the line markers.
    current, origin, lines = None, {}, []
    for line in code.splitlines():
        m = re.match(r'^# \d+ "([^"]+)"', line)
        if m:
            current = pathlib.Path(m.group(1)).name
            continue
        lines.append(line)
        for name in re.findall(r"\b(pidail_\w+)\b", line):
            origin.setdefault(name, current)
    ast = c_parser.CParser().parse("\n".join(lines), "pidail.h")
    model = Model()
    model.headers = origin
    declared_structs = set()
    for ext in ast.ext:
        if isinstance(ext, c_ast.Typedef):
            t = ext.type
            if isinstance(t, c_ast.TypeDecl) and isinstance(t.type, c_ast.Struct):
                s = t.type
                if s.decls is None:
                    declared_structs.add(s.name)
                    if s.name not in model.structs:
                        model.opaque.append(s.name)
                        model.order.append(("opaque", s.name))
                else:
                    model.structs[s.name] = [(d.name, _ctype(d.type)) for d in s.decls]
                    model.order.append(("struct", s.name))
                continue
            if isinstance(t, c_ast.TypeDecl) and isinstance(t.type, c_ast.Enum):
                _add_enum(model, t.type)
                continue
            if ext.name in LIBC_TYPEDEFS:
                continue
            model.typedefs[ext.name] = _ctype(t)
            model.order.append(("typedef", ext.name))
        elif isinstance(ext, c_ast.Decl):
            if isinstance(ext.type, c_ast.FuncDecl):
                model.functions[ext.name] = (_ctype(ext.type.type), _params(ext.type.args))
                model.order.append(("function", ext.name))
            elif isinstance(ext.type, c_ast.Enum):
                _add_enum(model, ext.type)
            elif isinstance(ext.type, c_ast.Struct) and ext.type.decls is not None:
                model.structs[ext.type.name] = [(d.name, _ctype(d.type)) for d in ext.type.decls]
                model.order.append(("struct", ext.type.name))
    model.opaque = [n for n in model.opaque if n not in model.structs]
    model.order = [o for o in model.order if not (o[0] == "opaque" and o[1] in model.structs)]
    enum_constants = {c for vals in model.enums.values() for c, _ in vals}
    for name, value in sorted(values.items()):
        if name in enum_constants or name.endswith("_H") or name.startswith("PIDAIL_EXTERN"):
            continue
        (model.strings if isinstance(value, str) else model.constants)[name] = value
    return model


def _add_enum(model, enum):
    value, out = -1, []
    for e in enum.values.enumerators:
        value = _const_int(e.value) if e.value is not None else value + 1
        out.append((e.name, value))
    model.enums[enum.name] = out
    model.order.append(("enum", enum.name))


def main():
    m = build()
    print(f"{len(m.functions)} functions, {len(m.structs)} structs, {len(m.opaque)} handles, "
          f"{len(m.enums)} enums, {len(m.typedefs)} typedefs, {len(m.constants)} integer and "
          f"{len(m.strings)} string constants")
    for kind, name in m.order:
        print(f"  {kind:8} {name}  ({m.headers.get(name)})")
    for name, value in {**m.constants, **m.strings}.items():
        print(f"  const    {name} = {value!r}")


if __name__ == "__main__":
    sys.exit(main())
