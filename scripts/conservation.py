#!/usr/bin/python3
"""Energy and volume of a run, for the robustness checks of the hard cases (issue #7):
E = sum_i m_i (|u_i|^2 / 2 + g (y_i - y_ref)), m_i = rho V_i with the fluid particle volumes of
case.h5 (constant: the Jacobian is 1), y_ref the lowest bed point, against E(0); and the fluid
particle count. Prints one line per snapshot (every `every`) and a verdict line:
  max (E - E0)/E0 over the run (target <= +1 %), particles lost.
The solver checks the same E every step (guard.energy_gain) into run.h5 /monitors/energy; this reads
it back from the snapshots, for any run.
Usage: conservation.py OUT [every=10]"""
import os
import argparse
import re
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfsph import snapshot_files  # noqa: E402


def energy_history(out):
    """[(t, kinetic, potential, (E - E0)/E0, fluid particles, min zeta)] over the snapshots."""
    with h5py.File(out + "/case.h5", "r") as case:
        # The resolved case text stored in case.h5: [physics] rho and g as the solver used them.
        text = case["case"][()].decode()
        physics = text.split("[physics]", 1)[1].split("\n[", 1)[0]
        rho = float(re.search(r"^rho\s*=\s*([0-9.eE+-]+)", physics, re.M).group(1))
        g = float(re.search(r"^g\s*=\s*([0-9.eE+-]+)", physics, re.M).group(1))
        kind = case["particles/kind"][:]
        volume_of = dict(zip(case["particles/id"][:][kind == 0].tolist(),
                             case["particles/volume"][:][kind == 0].tolist()))
        y_ref = float(case["bottom/h"][:].min())
    rows, e0 = [], None
    for f in snapshot_files(out):
        with h5py.File(f, "r") as s:
            v = np.array([volume_of[i] for i in s["id"][:].tolist()])
            m = rho * v
            ek = float(0.5 * (m * (s["u"][:] ** 2 + s["v"][:] ** 2)).sum())
            ep = float((m * g * (s["y"][:] - y_ref)).sum())
            zeta = s["zeta"][:]
            t = float(s.attrs["time"])
        if e0 is None:
            e0 = ek + ep
        rows.append((t, ek, ep, (ek + ep - e0) / e0 if e0 > 0 else float("nan"), len(v),
                     float(zeta.min()) if zeta.size else float("nan")))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\nUsage")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", metavar="OUT", help="run folder (case.h5 and snapshots/)")
    parser.add_argument("every", metavar="EVERY", nargs="?", type=int, default=10,
                        help="print every EVERY-th snapshot, and always the last (default 10); "
                             "the verdict is over all of them")
    args = parser.parse_args()
    out, every = args.out, args.every
    rows = energy_history(out)
    if not rows:
        sys.exit(f"conservation: no snapshots in {out}/snapshots")
    print("t_s kinetic_J_per_m potential_J_per_m total_rel_change fluid_particles")
    for k, (t, ek, ep, rel, n, _) in enumerate(rows):
        if k % every == 0 or k == len(rows) - 1:
            print(f"{t:.3f} {ek:.4g} {ep:.6g} {rel:+.4%} {n}")
    worst = max(r[3] for r in rows)
    print(f"max energy change {worst:+.3%} (target <= +1 %), fluid particles {rows[0][4]} -> "
          f"{rows[-1][4]}")


if __name__ == "__main__":
    main()
