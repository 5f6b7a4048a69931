#!/usr/bin/python3
"""Per snapshot of a run: the fastest fluid particle (speed, where), how many exceed a speed, the
largest pressure and the highest particle: the numbers behind the READMEs' "max speed",
"splash" and "pressure spike" statements.
Usage: flow_extremes.py OUT [every=1] [fast=6.0 m/s]
  -> t, max |u| [m/s] at (xi, zeta), particles faster than `fast`, max p [Pa], max zeta [m]"""
import os
import argparse
import sys

import h5py, numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfsph import snapshot_files  # noqa: E402


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\nUsage")[0],
        epilog="Prints one line per snapshot: t, max |u| [m/s] at (xi, zeta), particles faster "
               "than FAST,\nmax p [Pa], max zeta [m].",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", metavar="OUT", help="run folder (snapshots/)")
    parser.add_argument("every", metavar="EVERY", nargs="?", type=int, default=1,
                        help="every EVERY-th snapshot, and always the last (default 1)")
    parser.add_argument("fast", metavar="FAST", nargs="?", type=float, default=6.0,
                        help="count the particles faster than this [m/s] (default 6.0)")
    args = parser.parse_args()
    out, fast = args.out, args.fast
    files = snapshot_files(out, args.every)
    if not files:
        sys.exit(f"flow_extremes: no snapshots in {out}/snapshots")
    print("t_s max_speed_m_s at_xi_m at_zeta_m faster_than_%g max_p_Pa max_zeta_m" % fast)
    for f in files:
        with h5py.File(f, "r") as s:
            u, v, p = s["u"][:], s["v"][:], s["p"][:]
            xi, zeta = s["xi"][:], s["zeta"][:]
            speed = np.hypot(u, v)
            k = int(speed.argmax())
            print(f"{s.attrs['time']:.3f} {speed[k]:.2f} {xi[k]:.3f} {zeta[k]:.3f} "
                  f"{int((speed > fast).sum())} {p.max():.0f} {zeta.max():.3f}")


if __name__ == "__main__":
    main()
