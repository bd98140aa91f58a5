"""Finding the library: PIDAIL_LIBRARY, PIDAIL_LIB_DIR, the loader path, and the ABI check."""
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

import pidail
from pidail import _lib

from . import _support

_PROBE = "import pidail; print(pidail.library_path()); print(pidail.version())"


def _run(extra_env):
    """Import pidail in a fresh interpreter with only `extra_env` telling it where the library is."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PIDAIL_") and k != "LD_LIBRARY_PATH"}
    env["PYTHONPATH"] = str(_support.PACKAGE_ROOT)
    env.update(extra_env)
    return subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=60)


class LoadingTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        loaded = pathlib.Path(pidail.library_path())
        if not loaded.is_absolute():
            raise unittest.SkipTest("the library was loaded by name; these tests need its directory")
        cls.library = loaded
        cls.directory = loaded.parent

    def test_pidail_library_names_the_file(self):
        result = _run({"PIDAIL_LIBRARY": str(self.library)})
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.splitlines()[0], str(self.library))

    def test_pidail_lib_dir_names_the_directory(self):
        result = _run({"PIDAIL_LIB_DIR": str(self.directory)})
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(result.stdout.splitlines()[0].startswith(str(self.directory)))

    def test_the_loader_path_finds_the_soname(self):
        if not (self.directory / _lib.SONAME).exists():
            self.skipTest(f"no {_lib.SONAME} beside {self.library}")
        result = _run({"LD_LIBRARY_PATH": str(self.directory)})
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.splitlines()[1], pidail.version())

    def test_a_missing_file_is_an_import_error_naming_it(self):
        result = _run({"PIDAIL_LIBRARY": "/nonexistent/libpidail.so"})
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("ImportError", result.stderr)
        self.assertIn("/nonexistent/libpidail.so", result.stderr)
        self.assertIn("PIDAIL_LIBRARY", result.stderr)

    def test_another_library_is_refused(self):
        libm = "libm.so.6"
        result = _run({"PIDAIL_LIBRARY": libm})
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("ImportError", result.stderr)
        self.assertIn("not libpidail", result.stderr)

    def test_a_library_of_another_abi_is_refused(self):
        compiler = shutil.which("cc") or shutil.which("gcc")
        if compiler is None:
            self.skipTest("no C compiler to build a library of another ABI")
        with tempfile.TemporaryDirectory() as tmp:
            source = pathlib.Path(tmp, "fake.c")
            other = pidail.ABI_VERSION + 1  # the next minor release's: (0 << 16) | (MINOR + 1)
            source.write_text(f"unsigned pidail_abi_version(void) {{ return {other}; }}\n")
            library = pathlib.Path(tmp, "libpidail.so")
            subprocess.run([compiler, "-shared", "-fPIC", "-o", str(library), str(source)], check=True)
            result = _run({"PIDAIL_LIBRARY": str(library)})
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("ImportError", result.stderr)
        self.assertIn(f"ABI version {other} (0.{other})", result.stderr)
        self.assertIn(f"written for ABI {pidail.ABI_VERSION}", result.stderr)


if __name__ == "__main__":
    unittest.main()
