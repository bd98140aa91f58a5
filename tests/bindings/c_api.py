"""The public C API as the headers declare it: functions, structs, enums.

A small parser for pidail's own headers (one declaration per statement,
Doxygen comments), shared by the binding checks: they compare what a binding
declares with what the headers and the built library export.
"""
import pathlib
import re
import subprocess

HEADER_DIR = pathlib.Path(__file__).resolve().parents[2] / "include" / "pidail"


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _header_text():
    return "\n".join(_strip_comments(p.read_text()) for p in sorted(HEADER_DIR.glob("*.h")))


def _struct_tags():
    """Struct tags that a header typedefs to the same name (`typedef struct X X;`, opaque or with a
    body): in C, `struct X` and `X` are then one type."""
    text = _header_text()
    return set(re.findall(r"typedef\s+struct\s+(\w+)\s+\1\s*;", text)) | \
        set(m.group(1) for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{.*?\}\s*\1\s*;", text, flags=re.S))


def _untag(ctype, tags):
    """'const struct pidail_clustering*' -> 'const pidail_clustering*' for a typedef'd tag (a header
    may name a forward-declared struct by its tag, so that it need not include the typedef's header)."""
    return re.sub(r"\bstruct\s+(\w+)", lambda m: m.group(1) if m.group(1) in tags else m.group(0), ctype)


def _parse_param(text):
    """'const float* obs' -> ('const float*', 'obs'); function pointers keep their whole text."""
    text = " ".join(text.split())
    pointer = re.match(r"^(.*)\(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", text)
    if pointer:
        return (text, pointer.group(2))
    array = re.match(r"^(.*?)\s*(\w+)\s*\[(\d+)\]$", text)
    if array:
        return (f"{array.group(1)}[{array.group(3)}]", array.group(2))
    m = re.match(r"^(.*?[\s*])(\w+)$", text)
    if not m:
        return (text, "")
    return (" ".join(m.group(1).replace("*", " * ").split()).replace(" *", "*"), m.group(2))


def functions():
    """{name: (return type, [(type, name), ...])} for every PIDAIL_API function."""
    out = {}
    tags = _struct_tags()
    for m in re.finditer(r"PIDAIL_API\s+([^;(]*?)\b(pidail_\w+)\s*\(([^;]*?)\)\s*;", _header_text()):
        ret = _untag(" ".join(m.group(1).replace("*", " * ").split()).replace(" *", "*"), tags)
        params = [] if m.group(3).strip() in ("", "void") else \
            [(_untag(t, tags), n) for t, n in (_parse_param(p) for p in _split_params(m.group(3)))]
        out[m.group(2)] = (ret, params)
    return out


def _split_params(text):
    depth, current, parts = 0, "", []
    for ch in text:
        if ch == "," and depth == 0:
            parts.append(current)
            current = ""
            continue
        depth += ch == "("
        depth -= ch == ")"
        current += ch
    parts.append(current)
    return [p.strip() for p in parts]


def structs():
    """{name: [(type, field), ...]} for every typedef'd struct with a body, fields in order."""
    out = {}
    tags = _struct_tags()
    for m in re.finditer(r"typedef\s+struct\s+(\w+)\s*\{(.*?)\}\s*(\w+)\s*;", _header_text(), flags=re.S):
        body = m.group(2)
        # A field may name a forward-declared struct by its tag too (base.h's progress policy).
        out[m.group(3)] = [(_untag(t, tags), n) for t, n in (_parse_param(f) for f in body.split(";") if f.strip())]
    return out


def enums():
    """{name: {constant: value}} for every enum in the headers."""
    out = {}
    for m in re.finditer(r"(?:typedef\s+)?enum\s+(\w+)\s*\{(.*?)\}", _header_text(), flags=re.S):
        values = {}
        for item in m.group(2).split(","):
            item = item.strip()
            if not item:
                continue
            name, _, value = item.partition("=")
            values[name.strip()] = int(value.strip(), 0)
        out[m.group(1)] = values
    return out


def exported_symbols(library):
    """The dynamic symbols `library` defines, as `nm -D --defined-only` lists them."""
    text = subprocess.run(["nm", "-D", "--defined-only", str(library)], check=True, capture_output=True, text=True)
    return {line.split()[-1] for line in text.stdout.splitlines() if line.strip()}


def struct_layout(tool):
    """Sizes and field offsets from the struct_layout helper: ({struct: (size, align)}, {(struct, field): (offset, size)})."""
    text = subprocess.run([str(tool)], check=True, capture_output=True, text=True).stdout
    sizes, fields = {}, {}
    for line in text.splitlines():
        parts = line.split()
        if parts[0] == "struct":
            sizes[parts[1]] = (int(parts[2]), int(parts[3]))
        else:
            fields[(parts[1], parts[2])] = (int(parts[3]), int(parts[4]))
    return sizes, fields


def typedefs():
    """{name: type} for every typedef of a plain type, e.g. pidail_status -> int32_t
    (struct, enum and function-pointer typedefs are not plain: see structs(), enums())."""
    return dict((m.group(2), m.group(1)) for m in
                re.finditer(r"typedef\s+((?:unsigned\s+)?\w+)\s+(pidail_\w+)\s*;", _header_text()))


def defines():
    """{name: body} of every object-like PIDAIL_ macro with a value, continuation lines joined;
    include guards, PIDAIL_API and the extern "C" brackets left out."""
    text = re.sub(r"\\\n", " ", _header_text())
    out = {}
    for m in re.finditer(r"(?m)^[ \t]*#[ \t]*define[ \t]+(PIDAIL_\w+)(?![\w(])[ \t]+(\S.*?)[ \t]*$", text):
        name = m.group(1)
        if name.endswith("_H") or name == "PIDAIL_API" or name.startswith("PIDAIL_EXTERN_C"):
            continue
        out[name] = " ".join(m.group(2).split())
    return out


def soname(library):
    """The DT_SONAME of a shared library, as `readelf -d` prints it, or None without one."""
    text = subprocess.run(["readelf", "-d", str(library)], check=True, capture_output=True, text=True).stdout
    m = re.search(r"\(SONAME\)\s+Library soname: \[([^\]]+)\]", text)
    return m.group(1) if m else None
