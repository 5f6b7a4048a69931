#!/usr/bin/python3
"""Still-water metrics of a bfsph run, over every snapshot after t = 0: max particle speed over
sqrt(gH), max |p - rho g (H - y)| over rho g H for particles off the surface and more than
`margin` from the side walls, the spread of the surface particles' heights, and the lowest zeta.
Usage: still_water_metrics.py OUT H [margin=0.1] [--every S]. Exit 1 if a target of the solver
issue fails (speed < 1 % sqrt(gH), pressure within 2 % of rho g H, surface flat within dx/2,
zeta > 0). --every S also prints, every S seconds, the largest speed, where it is and its growth
rate since the line before (a mode that grows from round-off shows as a steady rate).
Importable: metrics(OUT, H, margin) returns the numbers (scripts/report.py uses it)."""
import os
import argparse, sys
import h5py, numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfsph import snapshot_files  # noqa: E402

RHO, G = 1000.0, 9.81


def metrics(out, H, margin=0.1):
    """dict with speed, pressure (both relative), surface [m], surface_dx, zeta [m], dx,
    snapshots, t_end and ok (every target met). Raises FileNotFoundError without snapshots."""
    with h5py.File(out + "/case.h5", "r") as case:
        dx = float(case.attrs["dx"])
    worst = dict(speed=0.0, pressure=0.0, surface=0.0, zeta=np.inf)
    files = snapshot_files(out)
    if not files:
        raise FileNotFoundError(out + "/snapshots/: no snap_*.h5")
    for f in files:
        with h5py.File(f, "r") as s:
            if s.attrs["time"] == 0:
                continue  # the seeded state carries p = 0
            x, y, u, v, p = (s[k][:].astype(float) for k in ("x", "y", "u", "v", "p"))
            zeta, fs = s["zeta"][:].astype(float), s["free_surface"][:]
        inner = (x > x.min() + margin) & (x < x.max() - margin) & (fs == 0)
        worst["speed"] = max(worst["speed"], np.hypot(u, v).max() / np.sqrt(G * H))
        worst["pressure"] = max(worst["pressure"],
                                np.abs(p - RHO * G * (H - y))[inner].max() / (RHO * G * H))
        top = y[fs == 1]
        if top.size:
            worst["surface"] = max(worst["surface"], top.max() - top.min())
        worst["zeta"] = min(worst["zeta"], zeta.min())
    with h5py.File(files[-1], "r") as s:
        t_end = float(s.attrs["time"])
    worst.update(dx=dx, snapshots=len(files), t_end=t_end, surface_dx=worst["surface"] / dx)
    worst["ok"] = bool(worst["speed"] < 0.01 and worst["pressure"] < 0.02
                       and worst["surface"] < dx / 2 and worst["zeta"] > 0)
    return worst


def speed_series(out, H, every):
    """(t, max |u|/sqrt(gH), x, zeta, on the surface) of the fastest particle, every `every` s."""
    rows = []
    for f in snapshot_files(out):
        with h5py.File(f, "r") as s:
            t = float(s.attrs["time"])
            k = round(t / every)
            if t == 0 or abs(t - k * every) > 1e-6 * max(1.0, t):
                continue
            speed = np.hypot(s["u"][:].astype(float), s["v"][:].astype(float))
            i = int(np.argmax(speed))
            rows.append((t, speed[i] / np.sqrt(G * H), float(s["x"][i]), float(s["zeta"][i]),
                         bool(s["free_surface"][i])))
    return rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="a run folder (OUT/case.h5, OUT/snapshots)")
    ap.add_argument("H", type=float, help="still-water depth [m]")
    ap.add_argument("margin", type=float, nargs="?", default=0.1,
                    help="distance from the side walls left out of the pressure check [m]")
    ap.add_argument("--every", type=float, help="print the largest speed every this many s")
    a = ap.parse_args(argv[1:])
    out, H, margin = a.out, a.H, a.margin
    if a.every is not None:
        if not a.every > 0:
            ap.error("--every must be a positive number of seconds")
        last = None
        for t, speed, x, zeta, surface in speed_series(out, H, a.every):
            rate = (f", growth {np.log(speed / last[1]) / (t - last[0]):+.2f} /s"
                    if last and speed > 0 and last[1] > 0 else "")
            print(f"t = {t:g} s: max |u|/sqrt(gH) = {speed:.2e} at x = {x:.3f} m, "
                  f"zeta = {zeta:.3f} m{' (surface)' if surface else ''}{rate}")
            last = (t, speed)
    m = metrics(out, H, margin)
    print(f"snapshots {m['snapshots']} to t = {m['t_end']:g} s, dx = {m['dx']:g} m: "
          f"max |u|/sqrt(gH) = {m['speed']:.2e}, "
          f"max |p - rho g (H - y)|/(rho g H) = {m['pressure']:.2e}, "
          f"surface-particle height spread = {m['surface']:.2e} m ({m['surface_dx']:.2f} dx), "
          f"min zeta = {m['zeta']:.4f} m")
    return 0 if m["ok"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
