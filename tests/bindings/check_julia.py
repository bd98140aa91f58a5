#!/usr/bin/env python3
"""Structural check of the Julia bindings (bindings/julia/Pidail.jl) against the C API.

There is no Julia runtime on the machines that build pidail, so this proves, without running
Julia, what can be proved from the package's text, the public headers (read with c_api.py), the
built library's dynamic symbols and the struct_layout helper's sizes and offsets:

  1. every C function the package ccalls is exported by the library and declared in the headers;
  2. every exported C function is ccalled, and `C_FUNCTIONS` (what __init__ resolves) lists exactly
     the ccalled ones;
  3. each ccall is in the package's one form, `ccall(cfn(:name), Ret, (T1, T2), a, b)`, with as
     many arguments as the prototype and Julia types consistent with the C types;
  4. each mirror struct (a Julia struct named like the C one) has the C fields in C order, with
     types consistent with the C types and sizes and offsets equal to struct_layout's; every C
     struct the API needs is mirrored; every C enum is mirrored with the same constants and values;
  5. callbacks: each @cfunction matches a C callback signature, every C callback type has one,
     and each trampoline catches every exception (a Julia exception must not unwind through C);
  6. the package's own rules: every status-returning call is checked, calls that can run Julia
     callbacks rethrow their exceptions, Julia memory C reads through pointers is GC-preserved,
     handles free through their C `_free` with a finalizer and an idempotent close, exports are
     defined and the tests and examples call only exported names, includes exist, Project.toml
     declares what the code loads, and every Julia file's blocks and brackets balance.

It prints one line per problem and a summary, and exits 0 only when there is none.

    check_julia.py --library /tmp/pidail-dev/lib/libpidail.so --layout /tmp/pidail-dev/bin/struct_layout
    check_julia.py ... --self-test    # break copies of the package and confirm each break is caught
"""
import argparse
import pathlib
import re
import shutil
import sys
import tempfile
import tomllib
import uuid

sys.dont_write_bytecode = True  # leave no __pycache__ in the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import c_api  # noqa: E402  (the shared header parser beside this file)

REPO = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_PACKAGE = REPO / "bindings" / "julia" / "Pidail.jl"
EXTRA_JULIA_DIRS = [REPO / "examples" / "julia"]

# C functions that may run Julia code (host environment or policy callbacks) besides those whose
# def has a progress callback or that take a pidail_progress_fn: a wrapper of one must rethrow
# what a callback stored (`rethrow_pending`).
HOST_CALLBACK_RUNNERS = {
    "pidail_env_reset", "pidail_env_step", "pidail_env_step_discrete", "pidail_collect", "pidail_evaluate",
    "pidail_policy_act", "pidail_policy_act_discrete", "pidail_policy_act_batch",
}

# ---------------------------------------------------------------------------------------------
# Reading Julia: comments and string contents blanked (newlines kept, so offsets and line numbers
# stay those of the file), then balanced brackets, top-level commas and keyword blocks.
# ---------------------------------------------------------------------------------------------


def _blank(text):
    return "".join("\n" if ch == "\n" else " " for ch in text)


def _skip_interpolation(text, j):
    """j is just after `$(`; return the index after the matching `)` (strings inside skipped)."""
    depth = 1
    while j < len(text):
        ch = text[j]
        if ch == '"':
            j = _string_end(text, j)
            continue
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
            if depth == 0:
                return j + 1
        j += 1
    return j


def _string_end(text, i):
    """i is at an opening quote (single or triple); return the index after the closing one."""
    delim = '"""' if text.startswith('"""', i) else '"'
    j = i + len(delim)
    while j < len(text):
        if text[j] == "\\":
            j += 2
            continue
        if text.startswith(delim, j):
            return j + len(delim)
        if text.startswith("$(", j):
            j = _skip_interpolation(text, j + 2)
            continue
        j += 1
    return j


def strip_julia(text):
    """The code of a Julia file with comments and the insides of string and char literals blanked."""
    out = []
    i, n = 0, len(text)
    prev = ""  # the last non-space code character
    while i < n:
        ch = text[i]
        if text.startswith("#=", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("#=", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("=#", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(_blank(text[i:j]))
            i = j
            continue
        if ch == "#":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
            continue
        if ch == '"':
            j = _string_end(text, i)
            q = 3 if text.startswith('"""', i) else 1
            out.append('"' * q + _blank(text[i + q:max(i + q, j - q)]) + '"' * q)
            i = j
            prev = '"'
            continue
        if ch == "'":
            if prev and (prev.isalnum() or prev in "_)]}'.!"):
                out.append(ch)  # the adjoint operator
                i += 1
                prev = ch
                continue
            j = i + 1
            if j < n and text[j] == "\\":
                j += 2
            else:
                j += 1
            while j < n and text[j] != "'" and text[j] != "\n":
                j += 1
            j = min(n, j + 1)
            out.append("'" + _blank(text[i + 1:j - 1]) + "'")
            i = j
            prev = "'"
            continue
        out.append(ch)
        if not ch.isspace():
            prev = ch
        i += 1
    return "".join(out)


_OPEN = {"(": ")", "[": "]", "{": "}"}


def matching_close(code, i):
    """code[i] is an opening bracket; the index of its matching close (or -1)."""
    stack = []
    for j in range(i, len(code)):
        ch = code[j]
        if ch in _OPEN:
            stack.append(_OPEN[ch])
        elif ch in ")]}":
            if not stack or stack.pop() != ch:
                return -1
            if not stack:
                return j
    return -1


def split_top(text):
    """Split at commas outside brackets; stripped parts (a trailing comma leaves a last '')."""
    parts, depth, current = [], 0, []
    for ch in text:
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(current).strip())
            current = []
        else:
            current.append(ch)
    parts.append("".join(current).strip())
    if parts == [""]:
        return []
    return parts


def line_of(code, offset):
    return code.count("\n", 0, offset) + 1


_TOKEN = re.compile(r"@?[A-Za-z_][A-Za-z0-9_!]*|[()\[\]{}]")
_OPENERS = {"function", "macro", "module", "baremodule", "struct", "let", "do", "try", "quote", "while"}


def scan_blocks(code):
    """Keyword blocks of stripped Julia code: ([(keyword, start, end_after)], [(offset, problem)]).

    `for` and `if` open blocks only at their block's own bracket depth (elsewhere they are
    comprehension clauses); `end` inside brackets opened within the current block is an index.
    """
    blocks, problems = [], []
    stack = []      # open blocks: [keyword, start, bracket depth when opened]
    brackets = []   # open brackets: (char, offset)
    tokens = list(_TOKEN.finditer(code))
    for k, m in enumerate(tokens):
        tok, pos = m.group(0), m.start()
        if tok in "([{":
            brackets.append((tok, pos))
            continue
        if tok in ")]}":
            if not brackets or _OPEN[brackets[-1][0]] != tok:
                problems.append((pos, f"unmatched '{tok}'"))
            else:
                brackets.pop()
            continue
        if tok.startswith("@"):
            continue
        before = code[pos - 1] if pos > 0 else " "
        if before == ".":
            continue  # a field or qualified name, e.g. x.step
        if before == ":" and pos > 1 and code[pos - 2] in " \t\n(,[=":
            continue  # a quoted symbol such as :step
        block_depth = stack[-1][2] if stack else 0
        inside_new_brackets = len(brackets) > block_depth
        nxt = tokens[k + 1].group(0) if k + 1 < len(tokens) else ""
        if tok in _OPENERS:
            stack.append([tok, pos, len(brackets)])
        elif tok == "begin":
            if inside_new_brackets and brackets[-1][0] == "[":
                continue  # x[begin]
            stack.append([tok, pos, len(brackets)])
        elif tok in ("for", "if"):
            if not inside_new_brackets:
                stack.append([tok, pos, len(brackets)])
        elif tok in ("abstract", "primitive") and nxt == "type":
            stack.append([tok, pos, len(brackets)])
        elif tok == "end":
            if inside_new_brackets:
                continue  # x[end]
            if not stack:
                problems.append((pos, "'end' without an open block"))
                continue
            kw, start, _ = stack.pop()
            blocks.append((kw, start, m.end()))
    for kw, start, _ in stack:
        problems.append((start, f"'{kw}' block is never closed with 'end'"))
    for ch, pos in brackets:
        problems.append((pos, f"'{ch}' is never closed"))
    return blocks, problems


class JuliaFile:
    """One Julia source file: its text, stripped code and keyword blocks."""

    def __init__(self, path, root):
        self.path = path
        self.name = str(path.relative_to(root)) if root in path.parents else str(path)
        self.text = path.read_text()
        self.code = strip_julia(self.text)
        self.blocks, self.syntax_problems = scan_blocks(self.code)

    def where(self, offset):
        return f"{self.name}:{line_of(self.code, offset)}"

    def enclosing(self, offset, keyword="function"):
        """The innermost `keyword` block around offset, as (start, end), or None."""
        best = None
        for kw, start, end in self.blocks:
            if kw == keyword and start <= offset < end and (best is None or start > best[0]):
                best = (start, end)
        return best

    def function_text(self, offset):
        """The text of the function around offset: its block, or the one-line definition."""
        block = self.enclosing(offset)
        if block:
            return self.code[block[0]:block[1]]
        start = self.code.rfind("\n", 0, offset) + 1
        end = self.code.find("\n", offset)
        return self.code[start:end if end >= 0 else len(self.code)]

    def preserved(self, offset):
        """Whether offset lies in a `GC.@preserve ... begin ... end` block."""
        for kw, start, end in self.blocks:
            if kw == "begin" and start <= offset < end:
                line_start = self.code.rfind("\n", 0, start) + 1
                if "@preserve" in self.code[line_start:start]:
                    return True
        return False


# ---------------------------------------------------------------------------------------------
# The package's declarations, parsed from stripped code.
# ---------------------------------------------------------------------------------------------


class Call:
    def __init__(self, file, offset, kind, parts):
        self.file, self.offset, self.kind, self.parts = file, offset, kind, parts

    @property
    def where(self):
        return self.file.where(self.offset)


def find_calls(file, pattern, kind):
    """Calls `pattern(` ... `)` in file: each as a Call whose parts are its top-level arguments."""
    calls = []
    for m in re.finditer(pattern, file.code):
        open_at = m.end() - 1
        close_at = matching_close(file.code, open_at)
        if close_at < 0:
            continue
        calls.append(Call(file, m.start(), kind, split_top(file.code[open_at + 1:close_at])))
    return calls


def parse_tuple(text):
    """'(A, B)' -> (['A', 'B'], problem or None): a literal tuple of types, one-tuples with a comma."""
    text = text.strip()
    if not (text.startswith("(") and matching_close(text, 0) == len(text) - 1):
        return None, "the argument types are not a literal tuple"
    parts = split_top(text[1:-1])
    if not parts:
        return [], None
    trailing = parts[-1] == ""
    if trailing:
        parts = parts[:-1]
    if len(parts) == 1 and not trailing:
        return parts, "a one-element type tuple needs its trailing comma: (T,)"
    if any(p == "" for p in parts):
        return parts, "an empty element in the type tuple"
    return parts, None


def parse_structs(file):
    """{name: {'mutable', 'super', 'fields': [(name, type, offset)], 'start', 'end', 'file'}}."""
    structs = {}
    for m in re.finditer(r"(?m)^[ \t]*(mutable[ \t]+)?struct[ \t]+(\w+)(?:[ \t]*<:[ \t]*(\w+))?", file.code):
        start = m.start() + m.group(0).index("struct")
        block = next(((s, e) for kw, s, e in file.blocks if kw == "struct" and s == start), None)
        if block is None:
            continue
        inner = [(s, e) for kw, s, e in file.blocks if block[0] < s and e <= block[1]]
        body_start = file.code.find("\n", m.end())
        fields = []
        for fm in re.finditer(r"(?m)^[ \t]*(\w+)[ \t]*::[ \t]*([^=\n]+?)[ \t]*$", file.code[body_start:block[1]]):
            offset = body_start + fm.start()
            if any(s <= offset < e for s, e in inner):
                continue
            fields.append((fm.group(1), fm.group(2).replace(" ", ""), offset))
        structs[m.group(2)] = {"mutable": bool(m.group(1)), "super": m.group(3), "fields": fields,
                               "start": block[0], "end": block[1], "file": file}
    return structs


def parse_enums(file):
    """{name: (base type, {constant: value}, offset)} for every @enum."""
    enums = {}
    for m in re.finditer(r"@enum[ \t]+(\w+)(?:::(\w+))?", file.code):
        rest = file.code[m.end():]
        begin = re.match(r"[ \t]+begin\b", rest)
        if begin:
            block = next(((s, e) for kw, s, e in file.blocks if kw == "begin" and s == m.end() + begin.start()
                          + begin.group(0).index("begin")), None)
            body = file.code[m.end() + begin.end():(block[1] - 3) if block else len(file.code)]
            items = [x for x in re.split(r"[\n;]", body) if x.strip()]
        else:
            items = file.code[m.end():file.code.find("\n", m.end())].split()
        values, last = {}, -1
        for item in items:
            name, _, value = item.partition("=")
            name = name.strip()
            if not name:
                continue
            try:
                last = int(value.strip(), 0) if value.strip() else last + 1
            except ValueError:
                last = None
            values[name] = last
        enums[m.group(1)] = (m.group(2) or "Int32", values, m.start())
    return enums


def parse_symbol_tuple(file, name):
    m = re.search(r"const\s+" + name + r"\s*=\s*\(", file.code)
    if not m:
        return None
    close = matching_close(file.code, m.end() - 1)
    return re.findall(r":(\w+)", file.code[m.end():close])


def parse_function_defs(files):
    """{name: [(file, start, end)]} for every `function name(` block."""
    defs = {}
    for f in files:
        for kw, start, end in f.blocks:
            if kw != "function":
                continue
            m = re.match(r"function\s+(?:Base\.)?([A-Za-z_][\w!]*)", f.code[start:])
            if m:
                defs.setdefault(m.group(1), []).append((f, start, end))
    return defs


# ---------------------------------------------------------------------------------------------
# The C side and the mapping of C types to Julia types.
# ---------------------------------------------------------------------------------------------

_C_SCALARS = {
    "int32_t": "Int32", "uint32_t": "UInt32", "int64_t": "Int64", "uint64_t": "UInt64", "size_t": "Csize_t",
    "double": "Float64", "float": "Float32", "bool": "Bool", "uint8_t": "UInt8", "int8_t": "Int8",
    "int": "Int32", "void": "Cvoid", "pidail_status": "Int32",
}
_J_ALIASES = {
    "Cint": "Int32", "Cuint": "UInt32", "Clonglong": "Int64", "Culonglong": "UInt64", "Cdouble": "Float64",
    "Cfloat": "Float32", "Cuchar": "UInt8", "UInt": "Csize_t", "Nothing": "Cvoid",
}
_J_SIZES = {
    "Bool": 1, "UInt8": 1, "Int8": 1, "Cchar": 1, "Int16": 2, "UInt16": 2, "Int32": 4, "UInt32": 4,
    "Float32": 4, "Int64": 8, "UInt64": 8, "Float64": 8, "Csize_t": 8, "Int": 8, "Cstring": 8,
}


def canon(jtype):
    """A Julia type with spaces removed and C aliases resolved, recursively."""
    jtype = jtype.replace(" ", "")
    m = re.fullmatch(r"(\w+)\{(.*)\}", jtype)
    if m:
        return f"{m.group(1)}{{{','.join(canon(p) for p in split_top(m.group(2)))}}}"
    return _J_ALIASES.get(jtype, jtype)


class CApi:
    def __init__(self, library, layout):
        self.functions = c_api.functions()
        self.structs = c_api.structs()
        self.enums = c_api.enums()
        self.exported = {s for s in c_api.exported_symbols(library) if s.startswith("pidail_")}
        self.sizes, self.fields = c_api.struct_layout(layout)
        text = c_api._header_text()
        self.opaque = set(re.findall(r"typedef\s+struct\s+(\w+)\s+\1\s*;", text))
        self.enum_types = set(self.enums) | set(re.findall(r"typedef\s+enum\s+\w+\s*\{[^}]*\}\s*(\w+)\s*;", text))
        self.callbacks = self._callbacks(text)

    def _callbacks(self, text):
        """{label: (return type, [param types])} of every C callback type."""
        found = {}
        for m in re.finditer(r"typedef\s+([^;()]+?)\s*\(\s*\*\s*(pidail_\w+)\s*\)\s*\(([^;]*?)\)\s*;", text):
            found[m.group(2)] = (" ".join(m.group(1).split()), [c_api._parse_param(p)[0] for p in c_api._split_params(m.group(3))])
        for sname, fields in self.structs.items():
            for ftype, fname in fields:
                m = re.match(r"^(.*?)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", ftype)
                if m:
                    params = [c_api._parse_param(p)[0] for p in c_api._split_params(m.group(3))]
                    found[f"{sname}.{fname}"] = (" ".join(m.group(1).split()), params)
        return found


def expected_julia(capi, ctype, role, jenums):
    """Canonical Julia types acceptable for a C type; role: 'param', 'return', 'field' or 'callback'."""
    ctype = " ".join(ctype.split())
    if "(*" in ctype or ctype.endswith("_fn"):
        return {"Ptr{Cvoid}"}
    array = re.fullmatch(r"(.+)\[(\d+)\]", ctype)
    if array:
        return {f"NTuple{{{array.group(2)},{t}}}" for t in expected_julia(capi, array.group(1), "field", jenums)}
    base = " ".join(w for w in ctype.replace("*", " * ").split() if w != "const")
    level = base.count("*")
    name = base.replace("*", "").strip()

    def value_types(cname):
        if cname in _C_SCALARS:
            return {_C_SCALARS[cname]}
        if cname in capi.enum_types:
            return {"Int32"} | {j for j, c in jenums.items() if c == cname}
        if cname in capi.opaque:
            return {"Cvoid"}
        if cname in capi.structs:
            return {cname}
        return {f"<unknown C type {cname}>"}

    if level == 0:
        return value_types(name)
    if name == "char" and level == 1:
        return {"Cstring", "Ptr{UInt8}", "Ptr{Cchar}"}
    if name == "char" and level == 2:
        inner = {"Cstring", "Ptr{UInt8}", "Ptr{Cchar}"}
    else:
        inner = value_types(name)
        if name in capi.opaque:
            inner = {"Cvoid"}
        for _ in range(level - 1):
            inner = {f"Ptr{{{t}}}" for t in inner}
    result = {f"Ptr{{{t}}}" for t in inner}
    # A parameter may also be Ref{T} (ccall passes a pointer to the Ref's value), except a bare
    # opaque handle, which is passed as the handle object itself (Ptr{Cvoid}).
    if role == "param" and (name not in capi.opaque or level >= 2):
        result |= {f"Ref{{{t}}}" for t in inner}
    return result


def julia_layout(jtype, mirrors, jenums_base, memo):
    """(size, alignment) of a canonical Julia field type, or None when unknown."""
    if jtype in _J_SIZES:
        return (_J_SIZES[jtype], _J_SIZES[jtype])
    if jtype.startswith("Ptr{"):
        return (8, 8)
    m = re.fullmatch(r"NTuple\{(\d+),(.+)\}", jtype)
    if m:
        inner = julia_layout(m.group(2), mirrors, jenums_base, memo)
        return None if inner is None else (int(m.group(1)) * inner[0], inner[1])
    if jtype in jenums_base:
        base = canon(jenums_base[jtype])
        return (_J_SIZES[base], _J_SIZES[base]) if base in _J_SIZES else None
    if jtype in mirrors:
        if jtype not in memo:
            memo[jtype] = None  # guards against a struct containing itself
            offset, align = 0, 1
            for _, ftype, _ in mirrors[jtype]["fields"]:
                lay = julia_layout(canon(ftype), mirrors, jenums_base, memo)
                if lay is None:
                    return None
                offset = -(-offset // lay[1]) * lay[1] + lay[0]
                align = max(align, lay[1])
            memo[jtype] = (-(-offset // align) * align, align)
        return memo[jtype]
    return None


# ---------------------------------------------------------------------------------------------
# The checks.
# ---------------------------------------------------------------------------------------------


class Report:
    def __init__(self):
        self.problems = []
        self.counts = {}

    def problem(self, where, text):
        self.problems.append(f"{where}: {text}")

    def count(self, key, n=1):
        self.counts[key] = self.counts.get(key, 0) + n


def load_package(package):
    src = sorted((package / "src").glob("*.jl"))
    files = [JuliaFile(p, package) for p in src]
    tests = [JuliaFile(p, package) for p in sorted((package / "test").glob("*.jl"))]
    return files, tests


def check_package(package, library, layout, extra_dirs=()):
    report = Report()
    capi = CApi(library, layout)
    files, tests = load_package(package)
    if not files:
        report.problem(str(package), "no Julia sources in src/")
        return report
    extras = [JuliaFile(p, p.parent) for d in extra_dirs if d.is_dir() for p in sorted(d.glob("*.jl"))]

    # Syntax sanity of every Julia file: blocks and brackets balance.
    for f in files + tests + extras:
        report.count("Julia files parsed")
        for offset, text in f.syntax_problems:
            report.problem(f.where(offset), text)

    enums, mirrors, all_structs = {}, {}, {}
    for f in files:
        enums.update(parse_enums(f))
        for name, s in parse_structs(f).items():
            all_structs[name] = s
            if name in capi.structs:
                mirrors[name] = s

    jenum_to_c = check_enums(report, capi, enums, files)
    jenums_base = {name: base for name, (base, _, _) in enums.items()}
    ccalls = check_ccalls(report, capi, files, jenum_to_c)
    check_structs(report, capi, mirrors, jenum_to_c, jenums_base)
    check_callbacks(report, capi, files, jenum_to_c)
    check_rules(report, capi, files, ccalls)
    check_handles(report, capi, files, all_structs, ccalls)
    check_module(report, package, files, tests, enums, all_structs, tests + extras)
    return report


def check_enums(report, capi, enums, files):
    """Every C enum mirrored with the same constants and values; returns {julia enum: C enum}."""
    by_constants = {frozenset(values.items()): jname for jname, (_, values, _) in enums.items()}
    mapping = {}
    where = next((f.name for f in files if f.path.name == "structs.jl"), "package")
    for cname, constants in capi.enums.items():
        report.count("C enums checked")
        wanted = {k[len("PIDAIL_"):] if k.startswith("PIDAIL_") else k: v for k, v in constants.items()}
        jname = by_constants.get(frozenset(wanted.items()))
        if jname is None:
            close = [j for j, (_, vals, _) in enums.items() if set(vals) & set(wanted)]
            detail = f"; closest: {close[0]} = {enums[close[0]][1]}" if close else ""
            report.problem(where, f"C enum {cname} ({wanted}) has no Julia @enum with the same constants and values{detail}")
            continue
        base = canon(enums[jname][0])
        if base not in ("Int32", "UInt32"):
            report.problem(where, f"@enum {jname} mirrors {cname} but is based on {base}; C enums are 4 bytes")
        mapping[jname] = cname  # pidail's typedef names equal their enum tags
    return mapping


def check_ccalls(report, capi, files, jenum_to_c):
    calls = []
    for f in files:
        for m in re.finditer(r"@ccall\b", f.code):
            report.problem(f.where(m.start()), "@ccall is not this package's call form; write ccall(cfn(:name), ...)")
        calls += find_calls(f, r"(?<![\w@.])ccall\s*\(", "ccall")
    wrapped = {}
    for call in calls:
        report.count("ccalls parsed")
        if len(call.parts) < 3:
            report.problem(call.where, "a ccall needs a function, a return type and a type tuple")
            continue
        m = re.fullmatch(r"cfn\(\s*:(\w+)\s*\)", call.parts[0])
        if not m:
            report.problem(call.where, f"ccall target `{call.parts[0]}` is not cfn(:pidail_name)")
            continue
        name = m.group(1)
        wrapped.setdefault(name, []).append(call)
        call.name = name
        if name not in capi.exported:
            report.problem(call.where, f"{name} is not exported by the library (nm -D)")
        if name not in capi.functions:
            report.problem(call.where, f"{name} is not declared in the public headers")
            continue
        ret, params = capi.functions[name]
        types, trouble = parse_tuple(call.parts[2])
        if trouble:
            report.problem(call.where, f"{name}: {trouble}")
        if types is None:
            continue
        args = call.parts[3:]
        if len(types) != len(params):
            report.problem(call.where, f"{name} takes {len(params)} arguments in C but the ccall declares {len(types)} types")
        if len(args) != len(types):
            report.problem(call.where, f"{name}: the ccall declares {len(types)} types but passes {len(args)} arguments")
        want = expected_julia(capi, ret, "return", jenum_to_c)
        got = canon(call.parts[1])
        report.count("ccall types compared")
        if got not in want:
            report.problem(call.where, f"{name} returns C `{ret}`: Julia return type {call.parts[1]} should be one of {sorted(want)}")
        for i, ((ctype, pname), jtype) in enumerate(zip(params, types)):
            want = expected_julia(capi, ctype, "param", jenum_to_c)
            report.count("ccall types compared")
            if canon(jtype) not in want:
                report.problem(call.where, f"{name} argument {i + 1} ({pname}) is C `{ctype}`: Julia type {jtype} should be one of {sorted(want)}")
        if name.endswith("_def_init") and len(args) >= 2 and types:
            target = re.fullmatch(r"(?:Ptr|Ref)\{(\w+)\}", canon(types[0]))
            if target and f"sizeof({target.group(1)})" not in args[1].replace(" ", ""):
                report.problem(call.where, f"{name} must be given sizeof({target.group(1)}) as its size")
    for name in sorted(capi.exported | set(capi.functions)):
        report.count("C functions")
        if name in wrapped:
            report.count("C functions wrapped")
        else:
            report.problem("package", f"{name} is exported by pidail but never ccalled: it is not wrapped")
    for name in sorted(capi.exported ^ set(capi.functions)):
        report.problem("library", f"{name} is in only one of the library ({name in capi.exported}) and the headers ({name in capi.functions})")
    listed, where = None, "package"
    for f in files:
        found = parse_symbol_tuple(f, "C_FUNCTIONS")
        if found is not None and listed is None:
            listed, where = found, f.name
    if listed is None:
        report.problem(where, "no `const C_FUNCTIONS = (...)`: __init__ has nothing to resolve")
    else:
        for name in sorted(set(wrapped) - set(listed)):
            report.problem(where, f"{name} is ccalled but missing from C_FUNCTIONS, so __init__ never resolves it")
        for name in sorted(set(listed) - set(wrapped)):
            report.problem(where, f"{name} is in C_FUNCTIONS but never ccalled")
        if len(listed) != len(set(listed)):
            report.problem(where, "C_FUNCTIONS lists a name twice")
    return calls


def check_structs(report, capi, mirrors, jenum_to_c, jenums_base):
    needed = set()

    def need(ctype, why):
        base = " ".join(w for w in ctype.replace("*", " ").split() if w != "const")
        base = re.sub(r"\[\d+\]", "", base).strip()
        if base in capi.structs and base not in needed:
            needed.add(base)
            for ftype, _ in capi.structs[base]:
                need(ftype, why)

    for name, (ret, params) in capi.functions.items():
        for ctype, _ in [(ret, "")] + params:
            need(ctype, name)
    for _, (ret, params) in capi.callbacks.items():
        for ctype in [ret] + params:
            need(ctype, "callback")
    for name in sorted(set(capi.sizes) | needed):
        if name not in mirrors:
            report.problem("structs", f"C struct {name} is not mirrored (a Julia struct of that name in src/structs.jl)")
    memo = {}
    for name, s in sorted(mirrors.items()):
        report.count("mirror structs checked")
        where = s["file"].where(s["start"])
        cfields = capi.structs[name]
        jfields = s["fields"]
        cnames = [f for _, f in cfields]
        jnames = [f for f, _, _ in jfields]
        if cnames != jnames:
            report.problem(where, f"struct {name} fields {jnames} differ from C's {cnames} (names and order must match)")
        if s["mutable"]:
            report.problem(where, f"struct {name} is mutable: mirrors are isbits values kept in a Ref (nested mutable structs are not inline)")
        for (ctype, cname), (jname, jtype, offset) in zip(cfields, jfields):
            report.count("struct fields checked")
            fwhere = s["file"].where(offset)
            want = expected_julia(capi, ctype, "field", jenum_to_c)
            if canon(jtype) not in want:
                report.problem(fwhere, f"{name}.{jname} is C `{ctype}`: Julia type {jtype} should be one of {sorted(want)}")
        # Offsets, sizes and the struct's size from the Julia types by C's layout rules.
        offset, align = 0, 1
        for jname, jtype, foffset in jfields:
            lay = julia_layout(canon(jtype), mirrors, jenums_base, memo)
            if lay is None:
                report.problem(s["file"].where(foffset), f"{name}.{jname}: no known size for Julia type {jtype}")
                offset = None
                break
            offset = -(-offset // lay[1]) * lay[1]
            align = max(align, lay[1])
            expected = capi.fields.get((name, jname))
            if expected and expected != (offset, lay[0]):
                report.problem(s["file"].where(foffset), f"{name}.{jname} is at offset {offset} with size {lay[0]} in Julia "
                               f"but at offset {expected[0]} with size {expected[1]} in C (struct_layout)")
            offset += lay[0]
        if offset is not None and name in capi.sizes:
            size = -(-offset // align) * align
            if (size, align) != capi.sizes[name]:
                report.problem(where, f"struct {name} is {size} bytes aligned to {align} in Julia but "
                               f"{capi.sizes[name][0]} aligned to {capi.sizes[name][1]} in C (struct_layout)")


def check_callbacks(report, capi, files, jenum_to_c):
    defs = parse_function_defs(files)
    implemented = set()
    for f in files:
        for call in find_calls(f, r"@cfunction\s*\(", "cfunction"):
            report.count("@cfunctions checked")
            if len(call.parts) != 3:
                report.problem(call.where, "@cfunction needs (function, return type, type tuple)")
                continue
            fname, ret, tuple_text = call.parts
            types, trouble = parse_tuple(tuple_text)
            if trouble:
                report.problem(call.where, f"@cfunction({fname}): {trouble}")
            if types is None:
                continue
            if fname.startswith("$"):
                report.problem(call.where, f"@cfunction({fname}) is a closure cfunction; use a top-level trampoline and user_data")
                continue
            matches = []
            for label, (cret, cparams) in capi.callbacks.items():
                if len(cparams) != len(types):
                    continue
                ok = canon(ret) in expected_julia(capi, cret, "callback", jenum_to_c)
                ok = ok and all(canon(j) in expected_julia(capi, c, "callback", jenum_to_c) for c, j in zip(cparams, types))
                if ok:
                    matches.append(label)
            if not matches:
                report.problem(call.where, f"@cfunction({fname}, {ret}, {tuple_text}) matches no C callback signature "
                               f"({', '.join(sorted(capi.callbacks))})")
            implemented.update(matches)
            definitions = defs.get(fname, [])
            if len(definitions) != 1:
                report.problem(call.where, f"trampoline {fname} should be defined once with `function {fname}(`; found {len(definitions)}")
                continue
            dfile, start, end = definitions[0]
            body = dfile.code[start:end]
            head_open = body.index("(")
            head_close = matching_close(body, head_open)
            params = split_top(body[head_open + 1:head_close])
            if len(params) != len(types):
                report.problem(dfile.where(start), f"trampoline {fname} takes {len(params)} arguments; its @cfunction passes {len(types)}")
            annotation = re.match(r"\s*::\s*([\w{}]+)", body[head_close + 1:])
            if not annotation or canon(annotation.group(1)) != canon(ret):
                report.problem(dfile.where(start), f"trampoline {fname} must declare its return type ::{ret}")
            kws = [kw for kw, s, e in dfile.blocks if start < s and e <= end]
            if "try" not in kws or not re.search(r"\bcatch\b", body):
                report.problem(dfile.where(start), f"trampoline {fname} must catch every exception (try ... catch): "
                               "a Julia exception must not unwind through C")
    for label in sorted(capi.callbacks):
        if label not in implemented:
            report.problem("callbacks", f"C callback {label} has no @cfunction trampoline")


def check_rules(report, capi, files, calls):
    progress_taking = set()
    for name, (_, params) in capi.functions.items():
        for ctype, _ in params:
            base = ctype.replace("const", "").replace("*", "").strip()
            # An input def (const) with a progress field; `_def_init` only writes one.
            takes_def = ctype.startswith("const") and any(f == "progress" for _, f in capi.structs.get(base, []))
            if ctype.endswith("_fn") or takes_def:
                progress_taking.add(name)
    runners = progress_taking | HOST_CALLBACK_RUNNERS
    for call in calls:
        name = getattr(call, "name", None)
        if name is None or name not in capi.functions:
            continue
        ret, params = capi.functions[name]
        text = call.file.function_text(call.offset)
        if ret == "pidail_status":
            report.count("status checks verified")
            if len(re.findall(r":" + name + r"\b", text)) < 2 or not re.search(r"\bcheck\(", text):
                report.problem(call.where, f"the status {name} returns is not checked (check(status, :{name}))")
        if name in runners and "rethrow_pending(" not in text:
            report.problem(call.where, f"{name} can run Julia callbacks: its wrapper must call rethrow_pending after the ccall")
        types, _ = parse_tuple(call.parts[2]) if len(call.parts) > 2 else (None, None)
        views = types and any(canon(t) == "Ref{pidail_matrix_view}" and c.startswith("const")
                              for t, (c, _) in zip(types, params))
        pointers = re.search(r"\bpointer\(|box_pointer\(|space_to_c\(|progress_box\(", text)
        if (views or pointers) and not call.file.preserved(call.offset):
            report.count("GC.@preserve checks")
            report.problem(call.where, f"{name} reads Julia memory through a pointer: put the ccall in a GC.@preserve block")
        elif views or pointers:
            report.count("GC.@preserve checks")
    # No `return` inside GC.@preserve blocks: it would skip the end of the preserved region.
    for f in files:
        for kw, start, end in f.blocks:
            line_start = f.code.rfind("\n", 0, start) + 1
            if kw == "begin" and "@preserve" in f.code[line_start:start]:
                for m in re.finditer(r"\breturn\b", f.code[start:end]):
                    report.problem(f.where(start + m.start()), "`return` inside a GC.@preserve block; assign the block's value instead")


def check_handles(report, capi, files, structs, calls):
    frees = sorted(n for n in capi.functions if n.endswith("_free"))
    free_defs = {}
    for call in calls:
        name = getattr(call, "name", None)
        if name in frees:
            line_start = call.file.code.rfind("\n", 0, call.offset) + 1
            m = re.match(r"\s*free_handle\(\s*::\s*(\w+)", call.file.code[line_start:call.offset])
            if m:
                free_defs.setdefault(name, []).append(m.group(1))
            else:
                report.problem(call.where, f"{name} should be called only by a `free_handle(::Handle, p)` method")
    for name in frees:
        report.count("handle types checked")
        owners = free_defs.get(name, [])
        if len(owners) != 1:
            report.problem("handles", f"{name} should free exactly one handle type through free_handle; found {owners}")
            continue
        s = structs.get(owners[0])
        if s is None:
            report.problem("handles", f"handle type {owners[0]} (freed by {name}) is not defined")
            continue
        where = s["file"].where(s["start"])
        if not s["mutable"] or s["super"] != "Handle":
            report.problem(where, f"{owners[0]} must be `mutable struct {owners[0]} <: Handle`")
        if not s["fields"] or (s["fields"][0][0], canon(s["fields"][0][1])) != ("ptr", "Ptr{Cvoid}"):
            report.problem(where, f"{owners[0]}'s first field must be ptr::Ptr{{Cvoid}}")
        body = s["file"].code[s["start"]:s["end"]]
        if "owned(new(" not in body.replace(" ", ""):
            report.problem(where, f"{owners[0]}'s constructor must register its finalizer: owned(new(...))")
    code = "\n".join(f.code for f in files)
    release = re.search(r"function\s+release!\(h::Handle\)(.*?)\n\s*end\b", code, flags=re.S)
    if not release or not re.search(r"setfield!\(h,\s*:ptr,\s*C_NULL\).*free_handle\(", release.group(1), flags=re.S):
        report.problem("handles", "release! must set the pointer to C_NULL before freeing, so close and the finalizer free once")
    for pattern, what in [(r"function\s+Base\.close\(h::Handle\)", "Base.close(h::Handle)"),
                          (r"Base\.unsafe_convert\(::Type\{Ptr\{Cvoid\}\},\s*h::Handle\)", "Base.unsafe_convert(::Type{Ptr{Cvoid}}, h::Handle)"),
                          (r"finalizer\(release!,", "finalizer(release!, h)")]:
        if not re.search(pattern, code):
            report.problem("handles", f"missing {what}")


def check_module(report, package, files, tests, enums, structs, users=()):
    by_name = {f.path.name: f for f in files}
    main = by_name.get("Pidail.jl")
    if main is None:
        report.problem("src", "no src/Pidail.jl")
        return
    included = re.findall(r'include\("([^"]+)"\)', main.text)
    for name in included:
        if name not in by_name:
            report.problem(main.name, f'include("{name}") names a file that does not exist')
    for name in by_name:
        if name != "Pidail.jl" and name not in included:
            report.problem(f"src/{name}", "is never included by src/Pidail.jl")
    if not re.search(r"(?m)^module\s+Pidail\b", main.code):
        report.problem(main.name, "does not define `module Pidail`")
    if not re.search(r"function\s+__init__\(\)", main.code):
        report.problem(main.name, "has no __init__ (the library must be loaded when the module initialises)")
    code = "\n".join(f.code for f in files)
    constants = {c for _, values, _ in enums.values() for c in values}
    exported = []
    for m in re.finditer(r"(?m)^\s*export\s+(.+)$", main.code):
        exported += [x.strip() for x in m.group(1).split(",") if x.strip()]
    for name in exported:
        report.count("exports checked")
        n = re.escape(name)
        defined = (name in constants or name in enums or name in structs
                   or re.search(r"function\s+(?:Base\.)?" + n + r"\s*\(", code)
                   or re.search(r"(?m)^\s*(?:Base\.)?" + n + r"\s*\([^\n]*\)\s*(?:where[^=\n]*)?=[^=]", code)
                   or re.search(r"(?:abstract\s+type|const)\s+" + n + r"\b", code))
        if not defined:
            report.problem(main.name, f"exported `{name}` is not defined in the package")
    # Project.toml: identity, compat, and every module the code loads declared.
    project_path = package / "Project.toml"
    try:
        project = tomllib.loads(project_path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as err:
        report.problem("Project.toml", f"unreadable: {err}")
        return
    if project.get("name") != "Pidail":
        report.problem("Project.toml", "name must be Pidail")
    try:
        uuid.UUID(project.get("uuid", ""))
    except ValueError:
        report.problem("Project.toml", "uuid is not a UUID")
    if project.get("version") != "0.1.0":
        report.problem("Project.toml", "version must be 0.1.0")
    if project.get("compat", {}).get("julia") != "1.6":
        report.problem("Project.toml", 'compat must say julia = "1.6"')
    deps = project.get("deps", {})
    for f in files:
        for m in re.finditer(r"(?m)^\s*(?:using|import)\s+([A-Za-z_]\w*)", f.code):
            report.count("module loads checked")
            if m.group(1) not in ("Base", "Core") and m.group(1) not in deps:
                report.problem(f.where(m.start()), f"loads {m.group(1)}, which Project.toml's [deps] lacks")
    extras = project.get("extras", {})
    targets = project.get("targets", {}).get("test", [])
    if "Test" not in extras or "Test" not in targets:
        report.problem("Project.toml", "Test must be in [extras] and in [targets] test")
    for f in tests:
        for m in re.finditer(r"(?m)^\s*using\s+([\w, ]+)", f.code):
            for mod in [x.strip() for x in m.group(1).split(",")]:
                if mod and mod != "Pidail" and mod not in extras and mod not in deps:
                    report.problem(f.where(m.start()), f"the tests load {mod}, which is neither a dependency nor a test extra")
    if not (package / "test" / "runtests.jl").is_file():
        report.problem("test", "no test/runtests.jl")
    # Code that does `using Pidail` (the tests, the examples) may call only exported names, or
    # must qualify them (Pidail.name): an unexported call would be an UndefVarError at run time.
    # (methods added to Base functions, `Base.length(ds::Dataset)`, are Base's names, not Pidail's)
    internal = set(structs) | set(re.findall(r"\bfunction\s+([A-Za-z_]\w*!?)\s*\(", code))
    internal |= set(re.findall(r"(?m)^\s*([A-Za-z_]\w*!?)\s*\([^\n]*\)\s*(?:where[^=\n]*)?=[^=]", code))
    internal -= set(exported)
    for f in users:
        own = set(re.findall(r"function\s+([A-Za-z_]\w*!?)\s*\(", f.code))
        for m in re.finditer(r"(?<![\w.@])([A-Za-z_]\w*!?)\(", f.code):
            name = m.group(1)
            if name in internal and name not in own:
                report.problem(f.where(m.start()), f"calls {name}, which Pidail does not export (write Pidail.{name})")


# ---------------------------------------------------------------------------------------------
# Self-test: break copies of the package in known ways and confirm each break is reported.
# ---------------------------------------------------------------------------------------------

MUTATIONS = [
    ("remove a wrapper (pidail_env_render)", "src/envs.jl",
     "status = ccall(cfn(:pidail_env_render), Int32, (Ptr{Cvoid}, Ptr{UInt8}, Csize_t, Int32, Int32),\n"
     "                   env, pixels, Csize_t(length(pixels)), Int32(width), Int32(height))",
     "status = Int32(0)", "pidail_env_render is exported by pidail but never ccalled"),
    ("add a field to a mirror struct", "src/structs.jl",
     "    terminated::Bool\n    truncated::Bool\nend", "    terminated::Bool\n    truncated::Bool\n    extra::Int32\nend",
     "pidail_step_result fields"),
    ("mistype an argument (UInt64 seed as Int64)", "src/envs.jl",
     "(Ptr{Cvoid}, UInt64, Ptr{Float32}, Csize_t),\n                   env, seed_value(seed)",
     "(Ptr{Cvoid}, Int64, Ptr{Float32}, Csize_t),\n                   env, seed_value(seed)",
     "pidail_env_reset argument 2 (seed)"),
    ("drop an argument type", "src/datasets.jl",
     "(Ptr{Cvoid}, Cstring), ds, path)", "(Ptr{Cvoid},), ds, path)", "pidail_dataset_save takes 2 arguments in C"),
    ("a one-element type tuple without its comma", "src/datasets.jl",
     "ccall(cfn(:pidail_dataset_free), Cvoid, (Ptr{Cvoid},), p)", "ccall(cfn(:pidail_dataset_free), Cvoid, (Ptr{Cvoid}), p)",
     "trailing comma"),
    ("swap two fields", "src/structs.jl",
     "    k::Int32\n    n_init::Int32\n", "    n_init::Int32\n    k::Int32\n", "pidail_kmeans_def fields"),
    ("a field of the wrong size", "src/structs.jl",
     "    standardize::Bool\n    threads::Int32\n    progress::Ptr{Cvoid}\n    user_data::Ptr{Cvoid}\n    algorithm",
     "    standardize::Int64\n    threads::Int32\n    progress::Ptr{Cvoid}\n    user_data::Ptr{Cvoid}\n    algorithm",
     "pidail_kmeans_def.standardize"),
    ("a symbol the library does not export", "src/clustering.jl",
     "nclusters(c::Clustering) = Int(ccall(cfn(:pidail_clustering_count)",
     "nclusters(c::Clustering) = Int(ccall(cfn(:pidail_clustering_total)",
     "pidail_clustering_total is not exported by the library"),
    ("a wrong return type", "src/clustering.jl",
     "inertia(c::Clustering) = ccall(cfn(:pidail_clustering_inertia), Float64,",
     "inertia(c::Clustering) = ccall(cfn(:pidail_clustering_inertia), Float32,",
     "pidail_clustering_inertia returns C `double`"),
    ("an enum value changed", "src/structs.jl",
     "PRUNE_ACTION_FREQUENCY = 3", "PRUNE_ACTION_FREQUENCY = 4", "C enum pidail_prune_method"),
    ("a callback signature changed", "src/callbacks.jl",
     "@cfunction(host_env_reset, Int32, (Ptr{Cvoid}, UInt64, Ptr{Float32}))",
     "@cfunction(host_env_reset, Int32, (Ptr{Cvoid}, Int64, Ptr{Float32}))", "matches no C callback signature"),
    ("a trampoline that does not catch", "src/callbacks.jl",
     "        return answer === false ? Int32(1) : Int32(0)\n    catch err\n        remember!(box, err)\n        return Int32(1)\n    end",
     "        return answer === false ? Int32(1) : Int32(0)\n    finally\n        nothing\n    end",
     "trampoline progress_trampoline must catch every exception"),
    ("an unchecked status", "src/datasets.jl",
     "    check(status, :pidail_dataset_save)\n", "", "the status pidail_dataset_save returns is not checked"),
    ("a callback exception not rethrown", "src/learners.jl",
     "    rethrow_pending(p, env)\n    check(status, :pidail_evaluate)", "    check(status, :pidail_evaluate)",
     "pidail_evaluate can run Julia callbacks"),
    ("a matrix view passed without GC.@preserve", "src/clustering.jl",
     "    status = GC.@preserve root begin\n        ccall(cfn(:pidail_clustering_predict)",
     "    status = begin\n        ccall(cfn(:pidail_clustering_predict)", "pidail_clustering_predict reads Julia memory"),
    ("return inside GC.@preserve", "src/clustering.jl",
     "        Int[Int(unsafe_load(p, i)) + 1 for i in 1:n]", "        return Int[Int(unsafe_load(p, i)) + 1 for i in 1:n]",
     "`return` inside a GC.@preserve block"),
    ("a handle without its finalizer", "src/datasets.jl",
     "Dataset(ptr::Ptr{Cvoid}) = owned(new(ptr, 0))", "Dataset(ptr::Ptr{Cvoid}) = new(ptr, 0)",
     "Dataset's constructor must register its finalizer"),
    ("a missing `end`", "src/pruning.jl",
     "        c_labels[i] = Int32(l - 1)\n    end\n", "        c_labels[i] = Int32(l - 1)\n", "is never closed"),
    ("a dependency missing from Project.toml", "Project.toml",
     'LinearAlgebra = "37e2e46d-f89d-539d-b4ee-838fcccc9c8e"\n', "", "loads LinearAlgebra"),
    ("an exported name left undefined", "src/Pidail.jl",
     "export check_experiment, run_experiment", "export check_experiment, run_experiment, run_experiments",
     "exported `run_experiments` is not defined"),
    ("an enum of the wrong size (layout)", "src/structs.jl",
     "@enum Activation::Int32 begin", "@enum Activation::Int64 begin",
     "pidail_network_def.activation is at offset 40 with size 8 in Julia"),
    ("a C struct left unmirrored", "src/structs.jl",
     "struct pidail_eval_result\n", "struct pidail_eval_results\n", "C struct pidail_eval_result is not mirrored"),
    ("a test calling an unexported function", "test/runtests.jl",
     "@test Pidail.abi_version() == Pidail.ABI_VERSION", "@test Pidail.abi_version() == Pidail.ABI_VERSION == check_abi(\"x\")",
     "calls check_abi, which Pidail does not export"),
    ("a function missing from C_FUNCTIONS", "src/library.jl",
     "    :pidail_abi_version,\n)", "\n)", "pidail_abi_version is ccalled but missing from C_FUNCTIONS"),
]


def self_test(package, library, layout):
    failures = 0
    with tempfile.TemporaryDirectory(prefix="pidail-julia-check-") as tmp:
        base = pathlib.Path(tmp) / "Pidail.jl"
        shutil.copytree(package, base)
        clean = check_package(base, library, layout)
        if clean.problems:
            print("self-test: the unmodified copy already has problems:")
            for p in clean.problems:
                print("  " + p)
            return 1
        print(f"self-test: the unmodified copy passes ({len(clean.counts)} kinds of checks)")
        for label, rel, old, new, expected in MUTATIONS:
            work = pathlib.Path(tmp) / "mutant"
            if work.exists():
                shutil.rmtree(work)
            shutil.copytree(package, work)
            target = work / rel
            text = target.read_text()
            if text.count(old) < 1:
                print(f"  FAIL {label}: the text to break was not found in {rel} (update MUTATIONS)")
                failures += 1
                continue
            target.write_text(text.replace(old, new, 1))
            problems = check_package(work, library, layout).problems
            hit = [p for p in problems if expected in p]
            if hit:
                print(f"  caught {label}: {hit[0]}")
            else:
                failures += 1
                print(f"  FAIL {label}: no problem mentions {expected!r}; got {problems[:3]}")
    print(f"self-test: {len(MUTATIONS) - failures} of {len(MUTATIONS)} deliberate breaks caught")
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--library", required=True, help="the built libpidail.so")
    parser.add_argument("--layout", required=True, help="the struct_layout helper")
    parser.add_argument("--package", default=str(DEFAULT_PACKAGE), help="the Julia package folder")
    parser.add_argument("--self-test", action="store_true", help="break temporary copies and confirm each is caught")
    args = parser.parse_args()
    package = pathlib.Path(args.package).resolve()
    if args.self_test:
        return self_test(package, args.library, args.layout)
    report = check_package(package, args.library, args.layout, EXTRA_JULIA_DIRS)
    for p in report.problems:
        print("problem: " + p)
    summary = ", ".join(f"{v} {k}" for k, v in report.counts.items())
    print(f"check_julia: {summary}")
    print(f"check_julia: {len(report.problems)} problem(s)")
    return 1 if report.problems else 0


if __name__ == "__main__":
    sys.exit(main())
