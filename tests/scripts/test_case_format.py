#!/usr/bin/python3
"""docs/case-format.md is the current `bfsph-preprocess --list-parameters` (`make case-format`
rewrites it), and scripts/case_format.py turns that listing into its tables.
Usage: test_case_format.py BFSPH_PREPROCESS"""
import os
import subprocess
import sys
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import case_format  # noqa: E402

PREPROCESS = None


class CaseFormatTest(unittest.TestCase):
    def test_the_document_is_current(self):
        r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "case_format.py"),
                            "--check", "--preprocess", PREPROCESS,
                            os.path.join(ROOT, "docs", "case-format.md")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_every_key_is_in_the_document(self):
        listing = subprocess.run([PREPROCESS, "--list-parameters"], capture_output=True,
                                 text=True, check=True, timeout=60).stdout
        with open(os.path.join(ROOT, "docs", "case-format.md")) as f:
            doc = f.read()
        sections = case_format.parse(listing)
        self.assertGreater(len(sections), 10)
        for name, _, keys in sections:
            self.assertIn(f"### `{name}`", doc)
            for key, *_ in keys:
                self.assertIn(f"| `{key}` |", doc)

    def test_parse(self):
        listing = ("[ppe]  — pressure Poisson equation\n"
                   "  solver  (one of a | b, default \"a\")\n      the solver\n      continued\n"
                   "  tolerance  (real in [1e-14, 0.01], required)\n      tolerance\n")
        self.assertEqual(case_format.parse(listing),
                         [("[ppe]", "pressure Poisson equation",
                           [["solver", "one of a | b", "\"a\"", "the solver continued"],
                            ["tolerance", "real in [1e-14, 0.01]", "required", "tolerance"]])])
        self.assertIn("| `solver` | one of a \\| b | \"a\" | the solver continued |",
                      case_format.block(listing))


if __name__ == "__main__":
    PREPROCESS = sys.argv.pop(1)
    unittest.main()
