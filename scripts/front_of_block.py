#!/usr/bin/python3
"""When the water that started in x < X0 first reaches x = X (e.g. the reservoir's water over a
sill crest, with a pool already beyond it): per run, the first snapshot time at which a particle
that started behind X0 lies at or beyond X, in the bed-following coordinate xi.
Usage: front_of_block.py OUT X0 X"""
import os
import argparse
import sys

import h5py, numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfsph import snapshot_files  # noqa: E402


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\nUsage")[0],
        epilog="Prints that time [s], or 'never'.",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", metavar="OUT", help="run folder (snapshots/)")
    parser.add_argument("x0", metavar="X0", type=float,
                        help="the block: particles with xi < X0 in the first snapshot [m]")
    parser.add_argument("x", metavar="X", type=float, help="the position to reach, in xi [m]")
    args = parser.parse_args()
    out, x0, x = args.out, args.x0, args.x
    files = snapshot_files(out)
    if not files:
        sys.exit(f"front_of_block: no snapshots in {out}/snapshots")
    with h5py.File(files[0], "r") as s:
        behind = set(s["id"][:][s["xi"][:] < x0].tolist())
    for f in files:
        with h5py.File(f, "r") as s:
            mask = np.isin(s["id"][:], list(behind))
            if mask.any() and s["xi"][:][mask].max() >= x:
                print(f"{s.attrs['time']:.3f}")
                sys.exit(0)
    print("never")


if __name__ == "__main__":
    main()
