#!/usr/bin/python3
"""scripts/new_case.py (make new-case): scaffolds a case from a CSV and from a CAD bed into a temp
geometries folder, bfsph-preprocess accepts both, and bad input leaves nothing behind.
Usage: test_new_case.py BFSPH_PREPROCESS"""
import math, os, subprocess, sys, tempfile, tomllib, unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
NEW_CASE = os.path.join(ROOT, "scripts", "new_case.py")
CADAM = os.path.join(ROOT, "geometries", "cadam_bump")
PREPROCESS = None  # set from argv


def new_case(geo, name, bed):
    return subprocess.run([sys.executable, NEW_CASE, name, bed, "--geometries", geo,
                           "--preprocess", PREPROCESS], capture_output=True, text=True)


def preprocess(case_toml, out):
    return subprocess.run([PREPROCESS, case_toml, "-o", out], capture_output=True, text=True)


def extent(bed):
    r = subprocess.run([PREPROCESS, "--print-bed-extent", bed], capture_output=True, text=True,
                       check=True)
    return {k: float(v) for k, v in (l.split(" = ") for l in r.stdout.splitlines())}


class NewCaseTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.geo = os.path.join(self.tmp.name, "geometries")
        # a surveyed profile: header, comment, semicolons, a bump plus deterministic "noise"
        self.x = np.linspace(0.5, 3.5, 61)
        self.z = 0.2 * np.exp(-((self.x - 2.0) / 0.3) ** 2) + 0.002 * np.sin(37 * self.x)
        self.csv = os.path.join(self.tmp.name, "survey.csv")
        with open(self.csv, "w") as f:
            f.write("# surveyed 2026\nstation_m;elevation_m\n")
            f.writelines(f"{a:.3f};{b:.6f}\n" for a, b in zip(self.x, self.z))

    def tearDown(self):
        self.tmp.cleanup()

    def leftovers(self):
        return sorted(os.listdir(self.geo)) if os.path.isdir(self.geo) else []

    def test_csv_case_preprocesses(self):
        r = new_case(self.geo, "my_reach", self.csv)
        self.assertEqual(r.returncode, 0, r.stderr)
        case_dir = os.path.join(self.geo, "my_reach")
        self.assertEqual(sorted(os.listdir(case_dir)), ["README.md", "bed.csv", "case.toml"])
        with open(os.path.join(case_dir, "case.toml"), "rb") as f:
            c = tomllib.load(f)
        self.assertEqual(c["geometry"]["bottom"], "bed.csv")
        self.assertEqual((c["geometry"]["x_min"], c["geometry"]["x_max"]), (0.5, 3.5))
        self.assertEqual(c["particles"]["dx"], 0.02)  # 150 columns
        zmin, zmax = self.z.round(6).min(), self.z.round(6).max()
        self.assertAlmostEqual(c["fluid"][0]["level"], zmin + 0.4 * (zmax - zmin), places=3)
        self.assertEqual([g["x"] for g in c["gauge"]], [1.25, 2.0, 2.75])
        with open(os.path.join(case_dir, "README.md")) as f:
            self.assertIn("| stage | command | result |", f.read())
        out = os.path.join(self.tmp.name, "out")
        p = preprocess(os.path.join(case_dir, "case.toml"), out)
        self.assertEqual(p.returncode, 0, p.stderr)
        with h5py.File(os.path.join(out, "case.h5"), "r") as f:
            self.assertGreater(int(f.attrs["n_fluid"]), 100)
            self.assertEqual(float(f.attrs["dx"]), 0.02)

    def test_extent_matches_the_preprocessor(self):
        e = extent(self.csv)
        self.assertEqual((e["x_min"], e["x_max"], e["points"]), (0.5, 3.5, 61))
        self.assertAlmostEqual(e["z_max"], self.z.round(6).max(), places=12)
        geo, csv = extent(os.path.join(CADAM, "bed.geo")), extent(os.path.join(CADAM, "bed.csv"))
        for k in ("x_min", "x_max", "z_min", "z_max"):
            self.assertAlmostEqual(geo[k], csv[k], places=9, msg=k)
        self.assertEqual((geo["x_max"], geo["z_max"]), (38.0, 0.4))

    def test_cad_case_preprocesses(self):
        r = new_case(self.geo, "cad_flume", os.path.join(CADAM, "bed.geo"))
        self.assertEqual(r.returncode, 0, r.stderr)
        toml = os.path.join(self.geo, "cad_flume", "case.toml")
        with open(toml, "rb") as f:
            c = tomllib.load(f)
        self.assertEqual((c["geometry"]["bottom"], c["geometry"]["x_max"]), ("bed.geo", 38.0))
        self.assertEqual(c["particles"]["dx"], 0.2)  # 190 columns
        self.assertEqual(c["fluid"][0]["level"], 0.16)
        p = preprocess(toml, os.path.join(self.tmp.name, "out_cad"))
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_existing_name_is_refused(self):
        self.assertEqual(new_case(self.geo, "my_reach", self.csv).returncode, 0)
        toml = os.path.join(self.geo, "my_reach", "case.toml")
        with open(toml, "a") as f:
            f.write("# edited by hand\n")
        r = new_case(self.geo, "my_reach", os.path.join(CADAM, "bed.geo"))
        self.assertEqual(r.returncode, 1)
        self.assertIn("already exists", r.stderr)
        with open(toml) as f:
            self.assertTrue(f.read().endswith("# edited by hand\n"))
        self.assertEqual(self.leftovers(), ["my_reach"])

    def test_bad_input_leaves_nothing(self):
        with open(self.csv, "a") as f:
            f.write("3.0;0.1\n")  # x goes back: an overhang, line 64
        r = new_case(self.geo, "bad", self.csv)
        self.assertEqual(r.returncode, 1)
        self.assertIn("survey.csv:64", r.stderr)
        for name, bed in [("../escape", self.csv), ("bad", self.csv + ".missing"),
                          ("bad", os.path.join(ROOT, "README.md"))]:
            self.assertEqual(new_case(self.geo, name, bed).returncode, 1, (name, bed))
        self.assertEqual(self.leftovers(), [])


if __name__ == "__main__":
    PREPROCESS = os.path.abspath(sys.argv.pop(1))
    unittest.main()
