#!/usr/bin/python3
"""`make help` (and `make` alone) lists every target the Makefile declares .PHONY, each with its
line of the Makefile's header."""
import os
import re
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class MakeHelpTest(unittest.TestCase):
    def test_every_phony_target_is_listed(self):
        with open(os.path.join(ROOT, "Makefile")) as f:
            phony = next(l for l in f if l.startswith(".PHONY:")).split(":", 1)[1].split()
        for args in (["help"], []):
            r = subprocess.run(["make", "--no-print-directory", "-C", ROOT, *args],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            listed = set(re.findall(r"^  make ([a-z-]+)", r.stdout, re.M))
            self.assertEqual(sorted(set(phony) - listed), [], r.stdout)
            self.assertNotRegex(r.stdout, r"(?m)^#")  # the comment markers are stripped


if __name__ == "__main__":
    unittest.main()
