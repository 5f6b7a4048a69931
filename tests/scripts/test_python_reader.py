#!/usr/bin/python3
"""python/bfsph, the run-folder reader: its README example runs on a real small run, and what it
returns agrees with the files. Usage: test_python_reader.py BIN_DIR"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
import bfsph  # noqa: E402

BIN = None


class PythonReaderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "run")
        case = os.path.join(ROOT, "geometries", "dam_break_flat", "case.toml")
        env = dict(os.environ, OMP_NUM_THREADS="1")
        for cmd in ([f"{BIN}/bfsph-preprocess", case, "--set", "particles.dx=0.0146",
                     "--set", "time.end=0.05", "--set", "time.output_interval=0.01", "-o", cls.out],
                    [f"{BIN}/bfsph-solve", cls.out, "--quiet"],
                    [f"{BIN}/bfsph-postprocess", cls.out, "--no-plots"]):
            r = subprocess.run(cmd, capture_output=True, text=True, env=env)
            assert r.returncode == 0, r.stdout + r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_readme_example_runs(self):
        with open(os.path.join(ROOT, "python", "README.md")) as f:
            code = re.search(r"```python\n(.*?)```", f.read(), re.S).group(1)
        self.assertLessEqual(len(code.strip().splitlines()), 12)
        code = code.replace("runs/dam_break_flat-0.0073", self.out)
        r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("dam_break_flat 0.0146 completed", r.stdout)
        self.assertIn("t = 0.050 s:", r.stdout)

    def test_what_it_reads_agrees_with_the_files(self):
        run = bfsph.Run(self.out)
        self.assertEqual(run.case["particles"]["dx"], 0.0146)
        self.assertEqual(len(run.snapshot_files()), 6)
        first, last = run.snapshot(0), run.snapshot(-1)
        self.assertEqual((first.time, last.time), (0.0, 0.05))
        self.assertEqual(len(last), int((run.initial.kind == 0).sum()))
        self.assertEqual(len(run.log.step), run.attributes["steps"])
        self.assertAlmostEqual(float(run.log.time[-1]), 0.05, places=12)
        self.assertEqual(run.attributes["run_identity"], last.run_identity)
        self.assertRegex(run.attributes["bfsph_commit"], r"^([0-9a-f]{40}(-dirty)?|unknown)$")
        self.assertEqual(len(run.gauges["t_s"]), 6)
        self.assertEqual(len(run.surface["t_s"]), 6 * 39)  # 0.584 m at dx = 0.0146: 39 stations
        self.assertEqual(run.bed.x.shape, run.bed.h.shape)
        self.assertEqual([s.time for s in run.snapshots(every=4)], [0.0, 0.04, 0.05])
        m = run.monitors
        self.assertEqual(len(m["energy"]["pressure_work"]), len(run.log.step))
        self.assertEqual(run.units("energy", "pressure_work"), "J/m")
        self.assertEqual(m["processes"]["commit"], [run.attributes["bfsph_commit"]])
        self.assertEqual(list(m["processes"]["steps"]), [run.attributes["steps"]])

    def test_a_folder_that_is_not_a_run_is_named(self):
        with self.assertRaisesRegex(FileNotFoundError, "no case.h5"):
            bfsph.Run(self.tmp.name)


if __name__ == "__main__":
    BIN = os.path.abspath(sys.argv.pop(1))
    unittest.main()
