"""examples/python/quickstart.py: runs, prints the C quickstart's table, and agrees with it when available."""
import os
import re
import subprocess
import sys
import unittest

from . import _support

SCRIPT = _support.REPO / "examples" / "python" / "quickstart.py"


def _run(*args, pythonpath=None):
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    return subprocess.run([sys.executable, str(SCRIPT), *args], env=env, capture_output=True, text=True, timeout=120)


@unittest.skipUnless(SCRIPT.exists(), "examples/python/quickstart.py is not in this checkout")
class QuickstartTest(unittest.TestCase):
    def test_prints_the_table_without_pythonpath(self):
        result = _run("0")  # the package is found relative to the repository
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stdout.splitlines()
        self.assertEqual(lines[0], "CartPole-v1, indecisive demonstrator, seed 0")
        self.assertEqual(lines[1], "  data        transitions BC return (50 episodes)")
        row = re.compile(r"^  (all|pruned) {4,}\s+(\d+) +(-?\d+\.\d) \+- +(\d+\.\d)$")
        all_row, pruned_row = row.match(lines[2]), row.match(lines[3])
        self.assertIsNotNone(all_row, lines[2])
        self.assertIsNotNone(pruned_row, lines[3])
        total, kept = int(all_row.group(2)), int(pruned_row.group(2))
        summary = re.match(r"^pruning removed (\d+) transitions: precision (\d\.\d\d), recall (\d\.\d\d) against", lines[4])
        self.assertIsNotNone(summary, lines[4])
        self.assertEqual(int(summary.group(1)), total - kept)
        self.assertEqual(len(lines), 5)

    def test_matches_the_c_quickstart_byte_for_byte(self):
        binary = os.environ.get("PIDAIL_C_QUICKSTART")
        if not binary:
            self.skipTest("PIDAIL_C_QUICKSTART (the built examples/c/quickstart) is not set")
        for seed in ("0", "2"):
            c = subprocess.run([binary, seed], capture_output=True, text=True, timeout=120)
            python = _run(seed, pythonpath=str(_support.PACKAGE_ROOT))
            self.assertEqual(python.returncode, 0, python.stderr)
            self.assertEqual(python.stdout, c.stdout)
