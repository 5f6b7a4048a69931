#!/usr/bin/python3
"""scripts/swe_reference.py against closed forms: still water over a sill stays still (the
hydrostatic reconstruction; submerged and with a dry crest), Ritter's dam break on a dry
frictionless bed (its rarefaction, the depth 4H₀/9 at the dam, the front where its depth is
1 cm), mass conservation between closed walls, friction slowing the front, the real cadam_bump
case read and scored against its data (and a run's gauges on the same points), and bad input."""
import os, subprocess, sys, tempfile, textwrap, unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import swe_reference as swe  # noqa: E402

SCRIPT = os.path.join(ROOT, "scripts", "swe_reference.py")
CADAM = os.path.join(ROOT, "geometries", "cadam_bump", "case.toml")


def cadam(test, *args):
    """The script on the real cadam_bump case, coarse (dx = 0.05 m) with the flume's n."""
    r = subprocess.run([sys.executable, SCRIPT, CADAM, "--dx", "0.05", "--n", "0.0125", *args],
                       capture_output=True, text=True)
    test.assertEqual(r.returncode, 0, r.stderr)
    return r


def write_case(folder, bed, levels, manning=None, end=1.0, x_max=20.0, gauges=()):
    with open(os.path.join(folder, "bed.csv"), "w") as f:
        f.write("# test bed\nx,z\n" + "".join(f"{x},{z}\n" for x, z in bed))
    physics = (f'friction = "manning"\nmanning_n = {manning}\n' if manning else "")
    fluids = "".join(f"[[fluid]]\ntype = \"level\"\nlevel = {lv}\nx0 = {a}\nx1 = {b}\n\n"
                     for lv, a, b in levels)
    gs = "".join(f"[[gauge]]\nname = \"{n}\"\nx = {x}\n\n" for n, x in gauges)
    path = os.path.join(folder, "case.toml")
    with open(path, "w") as f:
        f.write(textwrap.dedent(f"""\
            [geometry]
            bottom = "bed.csv"
            x_min = 0.0
            x_max = {x_max}

            [physics]
            g = 9.81
            """) + physics + f"\n[time]\nend = {end}\n\n" + fluids + gs)
    return path


class SweReferenceTest(unittest.TestCase):
    def test_still_water_over_a_sill_stays_still(self):
        # Submerged, and with the crest above the water (a dry crest between two pools).
        for level in (0.3, 0.15):
            with tempfile.TemporaryDirectory() as tmp:
                case = swe.Case(write_case(tmp, [(0, 0), (8, 0), (10, 0.2), (12, 0), (20, 0)],
                                           [(level, 0, 20)], manning=0.0125))
                _, _, (x, b, h, q) = swe.solve(case, 0.05, 2.0)
            wet = h > 0
            self.assertEqual(wet.all(), level > 0.2)
            self.assertLess(np.abs(h[wet] + b[wet] - level).max(), 1e-12)
            self.assertTrue((h[~wet] == 0).all())
            self.assertLess(np.abs(q).max(), 1e-12)

    def test_ritter_dam_break(self):
        g, h0, x0, t = 9.81, 0.5, 10.0, 0.8
        with tempfile.TemporaryDirectory() as tmp:
            case = swe.Case(write_case(tmp, [(0, 0), (20, 0)], [(h0, 0, x0)], end=t))
            _, _, (x, b, h, q) = swe.solve(case, 0.01, t)
        c0 = np.sqrt(g * h0)
        at_dam = np.interp(x0, x, h)
        self.assertAlmostEqual(at_dam / (4 * h0 / 9), 1, delta=0.02)
        # Where Ritter's depth is 1 cm: 2c0 − (x − x0)/t = √(9 g · 0.01).
        front = x[np.nonzero(h > 0.01)[0][-1]]
        exact = x0 + (2 * c0 - np.sqrt(9 * g * 0.01)) * t
        self.assertAlmostEqual((front - x0) / (exact - x0), 1, delta=0.03)
        # The rarefaction's depth profile: h = (2c0 − (x − x0)/t)² / (9g) between the fans.
        inside = (x > x0 - c0 * t + 0.2) & (x < x0 + 2 * c0 * t - 0.6)
        exact = (2 * c0 - (x[inside] - x0) / t) ** 2 / (9 * g)
        self.assertLess(np.abs(h[inside] - exact).max(), 0.02 * h0)

    def test_mass_conserved_over_a_sill(self):
        with tempfile.TemporaryDirectory() as tmp:
            case = swe.Case(write_case(tmp, [(0, 0), (14, 0.3), (20, 0)],
                                       [(0.5, 0, 6), (0.1, 16, 20)], manning=0.0125, end=6.0))
        x = (np.arange(400) + 0.5) * 0.05
        _, h_start, _ = swe.initial_state(case, x)
        _, _, (x, b, h, q) = swe.solve(case, 0.05, 6.0)
        self.assertGreater(h[x > 14].sum(), h_start[x > 14].sum())  # water crossed the sill
        self.assertAlmostEqual(h.sum() / h_start.sum(), 1, delta=1e-12)

    def test_friction_slows_the_front(self):
        fronts = []
        for n in (0, 0.03):
            with tempfile.TemporaryDirectory() as tmp:
                case = swe.Case(write_case(tmp, [(0, 0), (20, 0)], [(0.5, 0, 6)],
                                           manning=n or None, end=1.5))
            _, _, (x, b, h, q) = swe.solve(case, 0.02, 1.5)
            fronts.append(x[np.nonzero(h > 0.01)[0][-1]])
        self.assertLess(fronts[0], 19)  # the frictionless front is still inside the channel
        self.assertLess(fronts[1], fronts[0] - 0.5)

    def test_first_time_at_a_depth(self):
        t = np.array([0.0, 0.5, 1.0, 1.5])
        self.assertEqual(swe.first_time_at(t, [0.1, 0.2, 0.25, 0.3], 0.25), "1.00 s")
        self.assertEqual(swe.first_time_at(t, [0.1, 0.2, 0.2, 0.1], 0.25), "never")

    def test_cadam_case_against_its_data(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "g.csv")
            r = cadam(self, "--end", "6", "--out", out, "--windows", "2")
            self.assertIn("G10: RMSE", r.stdout)
            self.assertIn("G20 by window", r.stdout)
            # with the flume's friction the bore reaches G20 at 7.5 s, after these 6 s
            self.assertRegex(r.stdout, r"  G20: .*, bore >= 0.25 m at never")
            rows = np.loadtxt(out, delimiter=",", skiprows=1)
            self.assertEqual(rows.shape[1], 5)  # t and four gauges
            self.assertAlmostEqual(rows[-1, 0], 6.0)
            self.assertAlmostEqual(rows[0, 4], 0.15, places=6)  # G20 in the still pool
            # Its own gauges, read back as a run's, score what it printed for itself.
            run = os.path.join(tmp, "run")
            os.mkdir(run)
            os.replace(out, os.path.join(run, "gauges.csv"))
            again = cadam(self, "--end", "6", "--run", run)
            own = [float(l.split("RMSE ")[1].split(" m")[0]) for l in r.stdout.splitlines()
                   if l.startswith("  G10: ")]
            theirs = [float(l.split("RMSE ")[1].split(" m")[0]) for l in again.stdout.splitlines()
                      if l.startswith("G10 of ")]
            self.assertEqual(len(own), 1)
            self.assertAlmostEqual(own[0], theirs[0], delta=2e-4)
            # A run shorter than the model: both are scored over the run's 6 s only, window by
            # window on the same points.
            longer = cadam(self, "--end", "9", "--run", run, "--windows", "2")
            self.assertIn("scored over 0–6 s, the time the run covers", longer.stdout)
            # The model's own score counts only the measured points inside those 6 s.
            with open(os.path.join(ROOT, "geometries", "cadam_bump", "reference", "G10.csv")) as f:
                inside = sum(1 for l in f.read().splitlines()[1:] if float(l.split(",")[0]) <= 6)
            self.assertIn(f"  G10: RMSE {own[0]:.4f} m over {inside} points", longer.stdout)
            rows = [l.split() for l in longer.stdout.splitlines() if l.startswith("    ")]
            self.assertTrue(rows)
            self.assertTrue(all(float(row[0]) < 6 and len(row) == 4 for row in rows))
            self.assertTrue(all(abs(float(row[2]) - float(row[3])) < 2e-3 for row in rows))

    def test_bad_input_is_one_message(self):
        def run(*args):
            r = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertEqual(r.stdout, "")
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            return r.stderr

        with tempfile.TemporaryDirectory() as tmp:
            path = write_case(tmp, [(0, 0), (20, 0)], [(0.5, 0, 10)], gauges=[("G1", 12)])
            self.assertIn("--dx 0.0", run(path, "--dx", "0"))
            self.assertIn("--dx 30.0", run(path, "--dx", "30"))
            self.assertIn("--n abc", run(path, "--n", "abc"))
            out = os.path.join(tmp, "missing", "g.csv")
            self.assertIn("in no such folder", run(path, "--out", out))
            self.assertFalse(os.path.exists(os.path.dirname(out)))
            self.assertIn("a folder", run(path, "--out", tmp))
            self.assertIn("--out takes one n", run(path, "--n", "0,0.01", "--out",
                                                   os.path.join(tmp, "g.csv")))
            self.assertIn("--interval 0.0", run(path, "--interval", "0"))
            self.assertIn("--windows 1e-09", run(path, "--windows", "1e-9"))
            self.assertIn("positive and finite", run(path, "--end", "inf"))
            self.assertIn("positive and finite", run(path, "--end", "0"))
            # A successful --out leaves the file and no temporary beside it.
            good = subprocess.run([sys.executable, SCRIPT, path, "--dx", "0.5", "--end", "0.2",
                                   "--out", os.path.join(tmp, "g.csv")], capture_output=True)
            self.assertEqual(good.returncode, 0)
            self.assertEqual(sorted(f for f in os.listdir(tmp) if f.startswith("g.csv")),
                             ["g.csv"])
            with open(path, "a") as f:
                f.write('[[reference]]\nquantity = "gauge_depth"\ngauge = "G9"\nfile = "m.csv"\n')
            self.assertIn("gauge 'G9' is not a [[gauge]]", run(path))
            with open(os.path.join(tmp, "bed.csv"), "w") as f:
                f.write("x,z\n")
            self.assertIn("bed.csv: needs a header line and at least one row", run(path))
        with tempfile.TemporaryDirectory() as tmp:
            path = write_case(tmp, [(0, 0), (20, 0)], [(0.5, 0, 10)], gauges=[("G1", 25)])
            self.assertIn("[[gauge]] 1: x = 25.0 is outside", run(path))
        for name, edit, message in [
                ("case.toml", ("x_max = 20.0", "x_max = -1.0"), "x_max must be above x_min"),
                ("case.toml", ("x_max = 20.0\n", ""), "[geometry]: missing key 'x_max'"),
                ("case.toml", ("g = 9.81", "g = [9.81]"), "[physics]: g = [9.81] is not a number"),
                ("bed.csv", ("0.0,0\n20.0,0", "20.0,0\n0.0,0"), "x must increase")]:
            with tempfile.TemporaryDirectory() as tmp:
                path = write_case(tmp, [(0.0, 0), (20.0, 0)], [(0.5, 0, 10)])
                with open(os.path.join(tmp, name)) as f:
                    text = f.read()
                self.assertIn(edit[0], text)
                with open(os.path.join(tmp, name), "w") as f:
                    f.write(text.replace(edit[0], edit[1]))
                self.assertIn(message, run(path))
        with tempfile.TemporaryDirectory() as tmp:
            path = write_case(tmp, [(0, 0), (20, 0)], [(0.5, 0, 10)])
            with open(path, "a") as f:
                f.write('[[fluid]]\ntype = "polygon"\npoints = [[0, 0], [1, 0], [1, 1]]\n')
            self.assertIn("fluid 2 is 'polygon'", run(path))


if __name__ == "__main__":
    unittest.main()
