"""The generated cdef against the C compiler's layout, the headers, and the library's exports.

cffi lays out the cdef's structs itself (ABI mode compiles nothing), so a
cdef that no longer matches the headers shows here as a size or an offset
that differs from struct_layout's, before any call goes wrong.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import unittest

import pidail
from pidail import _cdef, _enums, _lib
from pidail._lib import ffi

from . import _support


def _complete_structs():
    """{name: [(field, cffi field)]} of every struct the cdef defines a body for (handles have none)."""
    out = {}
    for name in ffi.list_types()[1]:
        fields = ffi.typeof(f"struct {name}").fields
        if fields is not None:
            out[name] = fields
    return out


def _struct_layout(tool):
    """struct_layout's ({struct: (size, align)}, {(struct, field): (offset, size)})."""
    api = _support.c_api()
    if api is not None:
        return api.struct_layout(tool)
    # Outside a checkout: the helper's line format, read directly.
    text = subprocess.run([tool], check=True, capture_output=True, text=True).stdout
    sizes, fields = {}, {}
    for line in text.splitlines():
        parts = line.split()
        if parts[0] == "struct":
            sizes[parts[1]] = (int(parts[2]), int(parts[3]))
        else:
            fields[(parts[1], parts[2])] = (int(parts[3]), int(parts[4]))
    return sizes, fields


class StructLayoutTest(unittest.TestCase):
    """Every struct of the cdef has, under cffi, the size, alignment and field offsets struct_layout prints."""

    @classmethod
    def setUpClass(cls):
        tool = os.environ.get("PIDAIL_STRUCT_LAYOUT")
        if not tool:
            raise unittest.SkipTest("PIDAIL_STRUCT_LAYOUT is not set: no struct_layout helper to compare with")
        if not pathlib.Path(tool).exists():
            raise AssertionError(f"PIDAIL_STRUCT_LAYOUT={tool} does not exist")
        cls.sizes, cls.fields = _struct_layout(tool)
        cls.structs = _complete_structs()

    def test_every_struct_the_helper_lists_has_its_size_and_alignment(self):
        self.assertGreaterEqual(len(self.sizes), 21)
        for name, (size, align) in self.sizes.items():
            with self.subTest(struct=name):
                self.assertIn(name, self.structs, f"{name} is not defined by the cdef")
                self.assertEqual(ffi.sizeof(name), size)
                self.assertEqual(ffi.alignof(name), align)

    def test_every_field_the_helper_lists_has_its_offset_and_size(self):
        for (struct, field), (offset, size) in self.fields.items():
            with self.subTest(struct=struct, field=field):
                self.assertIn(struct, self.structs, f"{struct} is not defined by the cdef")
                declared = dict(self.structs[struct]).get(field)
                self.assertIsNotNone(declared, f"{struct}.{field} is not in the cdef")
                self.assertEqual(ffi.offsetof(struct, field), offset)
                self.assertEqual(ffi.sizeof(declared.type), size)

    def test_the_cdef_defines_no_struct_or_field_the_helper_does_not_know(self):
        self.assertEqual(set(self.structs), set(self.sizes))
        for name, fields in self.structs.items():
            for field, _ in fields:
                self.assertIn((name, field), self.fields, f"{name}.{field} is not in the C struct")


class HeaderAgreementTest(unittest.TestCase):
    """Field order, enum values and function arities of the cdef against the headers themselves."""

    @classmethod
    def setUpClass(cls):
        cls.api = _support.c_api()
        if cls.api is None:
            raise unittest.SkipTest("tests/bindings/c_api.py not found: not running from a repository checkout")

    def test_fields_are_in_the_headers_order(self):
        structs = _complete_structs()
        for name, fields in self.api.structs().items():
            with self.subTest(struct=name):
                self.assertEqual([f for f, _ in structs[name]], [f for _, f in fields])

    def test_enums_have_the_headers_values_and_the_package_exports_each(self):
        c_enums = self.api.enums()
        self.assertEqual(set(_enums.BY_C_NAME), set(c_enums))
        for c_name, values in c_enums.items():
            with self.subTest(enum=c_name):
                self.assertEqual(ffi.typeof(c_name).relements, values)
                py_enum = _enums.BY_C_NAME[c_name]
                self.assertIs(getattr(pidail, py_enum.__name__), py_enum)
                self.assertIn(py_enum.__name__, pidail.__all__)
                self.assertEqual(sorted(m.value for m in py_enum), sorted(values.values()))
                for member in py_enum:  # each member is its constant without the enum's shared prefix
                    constant = ffi.typeof(c_name).elements[member.value]
                    self.assertTrue(constant.endswith("_" + member.name), (constant, member.name))

    def test_every_header_function_is_declared_with_its_arity(self):
        functions = self.api.functions()
        self.assertEqual(set(_cdef.FUNCTIONS), set(functions))
        for name, (ret, params) in functions.items():
            with self.subTest(function=name):
                declared = ffi.typeof(getattr(_lib.lib, name))
                self.assertEqual(declared.kind, "function")
                self.assertEqual(len(declared.args), len(params))
                self.assertEqual(declared.result is ffi.typeof("void"), ret == "void")

    def test_the_committed_cdef_is_what_the_headers_generate(self):
        generator = _support.REPO / "bindings" / "generate" / "generate.py"
        if not generator.exists():
            self.skipTest("bindings/generate is not in this checkout")
        if shutil.which(os.environ.get("CC", "cc")) is None:
            self.skipTest("no C compiler: the header model needs one")
        command = [sys.executable, str(generator), "--check", "--only", "emit_python"]
        result = subprocess.run(command, capture_output=True, text=True, timeout=120)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)


class ExportsTest(unittest.TestCase):
    """The library exports exactly the functions the cdef declares."""

    def test_functions_lists_every_prototype_of_the_cdef(self):
        # The emitter writes one prototype a line: a name followed by "(" outside a typedef or a field.
        prototypes = re.findall(r"^[^(\n]*\b(pidail_\w+)\(", _cdef.CDEF, flags=re.M)
        self.assertEqual(list(_cdef.FUNCTIONS), prototypes)
        for name in prototypes:
            with self.subTest(function=name):
                self.assertEqual(ffi.typeof(getattr(_lib.lib, name)).kind, "function")

    def test_the_library_exports_exactly_the_declared_functions(self):
        api = _support.c_api()
        try:
            if api is not None:
                symbols = api.exported_symbols(_lib.path)
            else:
                command = ["nm", "-D", "--defined-only", _lib.path]
                nm = subprocess.run(command, check=True, capture_output=True, text=True)
                symbols = {line.split()[-1] for line in nm.stdout.splitlines() if line.strip()}
        except (OSError, subprocess.CalledProcessError) as exc:  # nm missing, or loaded by soname
            self.skipTest(f"cannot list the library's symbols: {exc}")
        self.assertEqual({s for s in symbols if s.startswith("pidail_")}, set(_cdef.FUNCTIONS))


class VersionTest(unittest.TestCase):
    def test_versions_agree(self):
        self.assertEqual(pidail.abi_version(), pidail.ABI_VERSION)
        # A patch release of the library may differ from the package's version; MAJOR.MINOR may not.
        self.assertEqual(pidail.version().split(".")[:2], pidail.__version__.split(".")[:2])
        major, minor, patch = (int(p) for p in pidail.version().split("."))
        self.assertEqual(pidail.version_number(), major * 10000 + minor * 100 + patch)
        self.assertEqual(pidail.ABI_VERSION, (major << 16) | minor)

    def test_the_soname_is_the_librarys_own(self):
        readelf = shutil.which("readelf")
        if readelf is None or not os.path.isabs(_lib.path):
            self.skipTest("no readelf, or the library was loaded by name")
        dynamic = subprocess.run([readelf, "-d", _lib.path], check=True, capture_output=True, text=True).stdout
        self.assertIn(f"[{_lib.SONAME}]", dynamic)

    def test_status_strings_come_from_the_library(self):
        self.assertEqual(pidail.status_string(pidail.Status.EINVAL), "invalid argument")
        self.assertEqual(pidail.status_string(-999), "unknown status")


if __name__ == "__main__":
    unittest.main()
