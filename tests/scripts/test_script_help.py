#!/usr/bin/python3
"""Every scripts/*.py and scripts/*/*.py answers --help: run in an empty folder, it exits 0, prints
a usage line and writes nothing there (a script that parsed sys.argv by hand took "--help" for a
run folder or an output file, and one wrote a file named --help). Scripts whose imports are not
installed are skipped, with the module named; the modules that the scripts import and that are
not commands themselves are listed in LIBRARIES and must stay quiet."""
import ast, glob, os, subprocess, sys, tempfile, unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.normpath(os.path.join(HERE, "..", "..", "scripts"))
PYTHON = "/usr/bin/python3" if os.access("/usr/bin/python3", os.X_OK) else sys.executable
TIMEOUT = 60

# Imported by the scripts, no command line of their own: --help runs them as a no-op.
LIBRARIES = set()


def scripts():
    return sorted(glob.glob(os.path.join(SCRIPTS, "*.py")) +
                  glob.glob(os.path.join(SCRIPTS, "*", "*.py")))


def missing_modules(path):
    """The modules that the script imports at its top level and that this Python cannot import
    (those next to the script are found as when it runs, and a module that one of them lacks is
    named too)."""
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read(), path)
    names = set()
    for node in tree.body:
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    names.discard("__future__")
    if not names:
        return []
    probe = ("import importlib, sys\n"
             "sys.path.insert(0, sys.argv[1])\n"
             "for name in sys.argv[2:]:\n"
             "    try:\n"
             "        importlib.import_module(name)\n"
             "    except ModuleNotFoundError as e:\n"
             "        print(e.name)\n")
    with tempfile.TemporaryDirectory() as tmp:
        r = subprocess.run([PYTHON, "-c", probe, os.path.dirname(path), *sorted(names)],
                           cwd=tmp, capture_output=True, text=True, timeout=TIMEOUT)
    if r.returncode != 0:
        raise RuntimeError(f"{path}: checking its imports failed:\n{r.stderr}")
    return sorted(set(r.stdout.split()))


class ScriptHelpTest(unittest.TestCase):
    def test_scripts_found(self):
        names = [os.path.relpath(p, SCRIPTS) for p in scripts()]
        self.assertIn("conservation.py", names)
        self.assertIn(os.path.join("peer_cadam", "gauges.py"), names)
        for name in LIBRARIES:
            self.assertIn(name, names, "LIBRARIES names a file that is gone")

    def test_help(self):
        for path in scripts():
            name = os.path.relpath(path, SCRIPTS)
            with self.subTest(script=name):
                missing = missing_modules(path)
                if missing:
                    print(f"skipped {name}: needs {', '.join(missing)}, not installed",
                          flush=True)
                    continue
                with tempfile.TemporaryDirectory() as tmp:
                    try:
                        r = subprocess.run([PYTHON, path, "--help"], cwd=tmp,
                                           stdin=subprocess.DEVNULL, capture_output=True,
                                           text=True, timeout=TIMEOUT)
                    except subprocess.TimeoutExpired:
                        self.fail(f"{name} --help ran longer than {TIMEOUT} s")
                    left = sorted(os.listdir(tmp))
                output = r.stdout + r.stderr
                self.assertEqual(r.returncode, 0, f"{name} --help:\n{output}")
                self.assertEqual(left, [], f"{name} --help wrote into the folder it ran in")
                if name in LIBRARIES:
                    with open(path, encoding="utf-8") as f:
                        self.assertNotIn("__main__", f.read(),
                                         f"{name} became a command: take it out of LIBRARIES")
                    self.assertEqual(output, "", f"{name} --help:\n{output}")
                else:
                    self.assertIn("usage:", output, f"{name} --help:\n{output}")


if __name__ == "__main__":
    unittest.main()
