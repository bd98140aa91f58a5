"""The ctypes declarations against the C compiler's layout, the headers and the library's exports."""
import ctypes
import os
import pathlib
import subprocess
import unittest

import pidail
from pidail import _lib, _structs, enums

from . import _support


class StructLayoutTest(unittest.TestCase):
    """Every Structure's size and field offsets equal what struct_layout prints."""

    @classmethod
    def setUpClass(cls):
        tool = os.environ.get("PIDAIL_STRUCT_LAYOUT")
        if not tool:
            raise unittest.SkipTest("PIDAIL_STRUCT_LAYOUT is not set: no struct_layout helper to compare with")
        if not pathlib.Path(tool).exists():
            raise AssertionError(f"PIDAIL_STRUCT_LAYOUT={tool} does not exist")
        api = _support.c_api()
        if api is not None:
            cls.sizes, cls.fields = api.struct_layout(tool)
        else:  # outside a checkout: the helper's line format, read directly
            text = subprocess.run([tool], check=True, capture_output=True, text=True).stdout
            cls.sizes, cls.fields = {}, {}
            for line in text.splitlines():
                parts = line.split()
                if parts[0] == "struct":
                    cls.sizes[parts[1]] = (int(parts[2]), int(parts[3]))
                else:
                    cls.fields[(parts[1], parts[2])] = (int(parts[3]), int(parts[4]))

    def test_every_struct_the_helper_lists_is_defined_with_its_size_and_alignment(self):
        self.assertGreaterEqual(len(self.sizes), 21)
        for name, (size, align) in self.sizes.items():
            with self.subTest(struct=name):
                self.assertIn(name, _structs.STRUCTS, f"{name} is not defined by the package")
                cls = _structs.STRUCTS[name]
                self.assertEqual(ctypes.sizeof(cls), size)
                self.assertEqual(ctypes.alignment(cls), align)

    def test_every_field_the_helper_lists_has_its_offset_and_size(self):
        for (struct, field), (offset, size) in self.fields.items():
            with self.subTest(struct=struct, field=field):
                cls = _structs.STRUCTS.get(struct)
                self.assertIsNotNone(cls, f"{struct} is not defined by the package")
                descriptor = getattr(cls, field, None)
                self.assertIsNotNone(descriptor, f"{struct}.{field} is not defined by the package")
                self.assertEqual(descriptor.offset, offset)
                self.assertEqual(descriptor.size, size)

    def test_the_package_defines_no_struct_or_field_the_helper_does_not_know(self):
        self.assertEqual(set(_structs.STRUCTS), set(self.sizes))
        for name, cls in _structs.STRUCTS.items():
            for field, _ in cls._fields_:
                self.assertIn((name, field), self.fields, f"{name}.{field} is not in the C struct")


class HeaderAgreementTest(unittest.TestCase):
    """Field order, enum values and function arities against the headers themselves."""

    @classmethod
    def setUpClass(cls):
        cls.api = _support.c_api()
        if cls.api is None:
            raise unittest.SkipTest("tests/bindings/c_api.py not found: not running from a repository checkout")

    def test_fields_are_in_the_headers_order(self):
        structs = self.api.structs()
        for name, cls in _structs.STRUCTS.items():
            with self.subTest(struct=name):
                self.assertEqual([f for f, _ in cls._fields_], [f for _, f in structs[name]])

    def test_enum_members_have_the_headers_values(self):
        c_enums = self.api.enums()
        self.assertEqual(set(enums.C_ENUMS), set(c_enums))
        for c_name, (py_enum, prefix) in enums.C_ENUMS.items():
            with self.subTest(enum=c_name):
                expected = {key[len(prefix):]: value for key, value in c_enums[c_name].items()}
                self.assertEqual({m.name: m.value for m in py_enum}, expected)

    def test_every_header_function_is_declared_with_its_arity(self):
        functions = self.api.functions()
        self.assertEqual(set(_lib.PROTOTYPES), set(functions))
        for name, (_, params) in functions.items():
            with self.subTest(function=name):
                restype, argtypes = _lib.PROTOTYPES[name]
                self.assertEqual(len(argtypes), len(params))
                self.assertEqual(getattr(_lib.lib, name).argtypes, argtypes)
                returns_void = functions[name][0] == "void"
                self.assertEqual(restype is None, returns_void)

    def test_every_parameter_and_return_type_matches_the_header(self):
        scalars = {
            "int32_t": ctypes.c_int32,
            "int64_t": ctypes.c_int64,
            "uint32_t": ctypes.c_uint32,
            "uint64_t": ctypes.c_uint64,
            "size_t": ctypes.c_size_t,
            "double": ctypes.c_double,
            "bool": ctypes.c_bool,
            "pidail_status": ctypes.c_int32,
            "pidail_action_kind": ctypes.c_int32,
            "const char*": ctypes.c_char_p,
            "pidail_progress_fn": _structs.ProgressFn,
        }

        def check(c_type, declared, where):
            if c_type in scalars:
                self.assertIs(declared, scalars[c_type], where)
            elif c_type.endswith("*"):
                is_pointer = declared is ctypes.c_void_p or issubclass(declared, ctypes._Pointer)
                self.assertTrue(is_pointer, f"{where}: {c_type} declared as {declared}")
            else:
                self.fail(f"{where}: no rule for the C type {c_type}")

        for name, (ret, params) in self.api.functions().items():
            restype, argtypes = _lib.PROTOTYPES[name]
            if ret != "void":
                check(ret, restype, f"{name} returns")
            for (c_type, param), declared in zip(params, argtypes):
                check(c_type, declared, f"{name}({param})")

    def test_the_library_exports_exactly_the_declared_functions(self):
        try:
            exported = {s for s in self.api.exported_symbols(_lib.path) if s.startswith("pidail_")}
        except (OSError, subprocess.CalledProcessError) as exc:  # nm missing, or loaded by soname
            self.skipTest(f"cannot list the library's symbols: {exc}")
        self.assertEqual(exported, set(_lib.PROTOTYPES))


class VersionTest(unittest.TestCase):
    def test_versions_agree(self):
        self.assertEqual(pidail.abi_version(), pidail.ABI_VERSION)
        # A patch release of the library may differ from the package's version; MAJOR.MINOR may not.
        self.assertEqual(pidail.version().split(".")[:2], pidail.__version__.split(".")[:2])
        major, minor, patch = (int(p) for p in pidail.version().split("."))
        self.assertEqual(pidail.version_number(), major * 10000 + minor * 100 + patch)
        self.assertEqual(pidail.ABI_VERSION, (major << 16) | minor)

    def test_status_strings_come_from_the_library(self):
        self.assertEqual(pidail.status_string(pidail.Status.EINVAL), "invalid argument")
        self.assertEqual(pidail.status_string(-999), "unknown status")


if __name__ == "__main__":
    unittest.main()
