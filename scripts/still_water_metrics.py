#!/usr/bin/python3
"""Still-water metrics of a bfsph run, over every snapshot after t = 0: max particle speed over
sqrt(gH), max |p - rho g (H - y)| over rho g H for particles off the surface and more than
`margin` from the side walls, the spread of the surface particles' heights, and the lowest zeta.
Usage: still_water_metrics.py OUT H [margin=0.1]. Exit 1 if a target of the solver issue fails
(speed < 1 % sqrt(gH), pressure within 2 % of rho g H, surface flat within dx/2, zeta > 0).
Importable: metrics(OUT, H, margin) returns the numbers (scripts/report.py uses it)."""
import sys
import h5py, numpy as np

from snapshots import snapshot_files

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


def main(argv):
    out, H = argv[1], float(argv[2])
    margin = float(argv[3]) if len(argv) > 3 else 0.1
    m = metrics(out, H, margin)
    print(f"snapshots {m['snapshots']} to t = {m['t_end']:g} s, dx = {m['dx']:g} m: "
          f"max |u|/sqrt(gH) = {m['speed']:.2e}, "
          f"max |p - rho g (H - y)|/(rho g H) = {m['pressure']:.2e}, "
          f"surface-particle height spread = {m['surface']:.2e} m ({m['surface_dx']:.2f} dx), "
          f"min zeta = {m['zeta']:.4f} m")
    return 0 if m["ok"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
