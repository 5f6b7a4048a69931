#!/usr/bin/python3
"""scripts/peer_cadam: gauges.py scores a series against the measured points as the RMSE of the
series interpolated onto them, with the first time it reaches 0.25 m; the peer case's smooth bed
lays its solid layers along the profile and keeps the staircase case's fluid particles (needs
python3-pysph, else skipped)."""
import importlib.util, os, subprocess, sys, tempfile, unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PEER = os.path.join(HERE, "..", "..", "scripts", "peer_cadam")
REFERENCE = os.path.join(HERE, "..", "..", "geometries", "cadam_bump", "reference")


def measured(name):
    d = np.genfromtxt(os.path.join(REFERENCE, name + ".csv"), delimiter=",", names=True)
    keep = (d["t_s"] >= 0) & (d["t_s"] <= 40)
    return d["t_s"][keep], d["depth_m"][keep]


class GaugesTest(unittest.TestCase):
    def test_a_constant_series_scores_its_distance_to_the_points(self):
        with tempfile.TemporaryDirectory() as tmp:
            t = np.arange(0, 40.05, 0.1)
            series = np.c_[t, np.full_like(t, 0.2), np.full_like(t, 0.1),
                           np.where(t >= 7.0, 0.3, 0.2), np.full_like(t, 0.1)]
            path = os.path.join(tmp, "s.csv")
            np.savetxt(path, series, delimiter=",", header="t_s,G10_top,G10_vol,G20_top,G20_vol",
                       comments="")
            out = subprocess.run([sys.executable, os.path.join(PEER, "gauges.py"), "csv", path,
                                  "0.04", "--window", "0", "41"], capture_output=True, text=True,
                                 check=True).stdout
        _, h10 = measured("G10")
        rmse_top = np.sqrt(np.mean((0.2 - h10) ** 2))
        rmse_vol = np.sqrt(np.mean((0.1 - h10) ** 2))
        line = [l for l in out.splitlines() if l.startswith("G10")][0]
        self.assertIn(f"top RMSE {rmse_top:.4f} m, bore >= 0.25 m at never", line)
        self.assertIn(f"vol RMSE {rmse_vol:.4f} m", line)
        self.assertIn(f"vol RMSE 0-41 s {rmse_vol:.4f} m", line)  # the window holds every point
        line = [l for l in out.splitlines() if l.startswith("G20")][0]
        self.assertIn("top RMSE", line)
        self.assertIn("bore >= 0.25 m at 7.00 s", line)


class BfsphRunTest(unittest.TestCase):
    def test_vol_counts_each_particles_own_volume(self):
        import h5py
        dx = 0.04
        with tempfile.TemporaryDirectory() as run:
            # a column of 5 particles at each of the two lattice columns in G10's strip, each of
            # area 0.9 dx^2 (a fitted column), and one far away
            x = np.r_[np.full(5, 25.5 - dx / 2), np.full(5, 25.5 + dx / 2), 10.0]
            y = np.r_[np.arange(5), np.arange(5), 0] * 0.9 * dx + 0.45 * dx
            ids = np.arange(len(x))[::-1]  # snapshot order differs from case.h5's
            with h5py.File(os.path.join(run, "case.h5"), "w") as c:
                c["particles/id"] = np.arange(len(x))
                c["particles/volume"] = np.full(len(x), 0.9 * dx * dx)
            os.mkdir(os.path.join(run, "snapshots"))
            with h5py.File(os.path.join(run, "snapshots", "snap_000000.h5"), "w") as f:
                f.attrs["time"] = 0.0
                f["x"], f["y"], f["id"] = x, y, ids
            sys.path.insert(0, PEER)
            import gauges
            row = gauges.read_bfsph(run, dx)[0]
        self.assertAlmostEqual(row[2], 10 * 0.9 * dx * dx / (2 * dx), places=12)  # G10 vol
        self.assertAlmostEqual(row[1], (4 * 0.9 + 0.45) * dx + dx / 2, places=12)  # G10 top
        self.assertEqual(row[4], 0.0)


@unittest.skipUnless(importlib.util.find_spec("pysph"), "python3-pysph is not installed")
class SmoothBedTest(unittest.TestCase):
    def test_solid_layers_follow_the_profile(self):
        sys.path.insert(0, PEER)
        import cadam_bump
        dx, layers = 0.04, 4
        xf, yf, _, xs, ys, *_ = cadam_bump.make_geometry(dx, layers, smooth=True)
        xf0, yf0, _, xs0, ys0, *_ = cadam_bump.make_geometry(dx, layers, smooth=False)
        np.testing.assert_array_equal(np.sort(xf + 1e3 * yf), np.sort(xf0 + 1e3 * yf0))
        inside = (xs > 0) & (xs < cadam_bump.L)
        depth = (cadam_bump.bed(xs[inside]) - ys[inside]) / dx - 0.5
        np.testing.assert_allclose(depth, np.round(depth), atol=1e-9)
        self.assertEqual(set(np.round(depth).astype(int)), set(range(layers)))
        # on the slopes the staircase's solid tops lie up to dx below the bed; the smooth ones dx/2
        on_sill = inside & (xs > 26) & (xs < 31)
        top = {}
        for x, y in zip(xs[on_sill], ys[on_sill]):
            top[x] = max(top.get(x, -1e9), y)
        gap = np.array([cadam_bump.bed(x) - y for x, y in top.items()])
        np.testing.assert_allclose(gap, dx / 2, atol=1e-9)


if __name__ == "__main__":
    unittest.main()
