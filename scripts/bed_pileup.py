#!/usr/bin/python3
"""Fluid particles held at the bed by the motion clamp (zeta <= 0.1 dx), per snapshot: the
diagnostic behind the CADAM README's lead on the bore blow-up.
Usage: bed_pileup.py OUT [every=1]  -> time, particles at the bed, of them flagged surface"""
import sys
import os
import argparse

import h5py

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfsph import snapshot_files  # noqa: E402


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.split("\nUsage")[0],
        epilog="Prints one line per snapshot: time, particles at the bed, of them flagged surface.",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", metavar="OUT", help="run folder (case.h5 and snapshots/)")
    parser.add_argument("every", metavar="EVERY", nargs="?", type=int, default=1,
                        help="every EVERY-th snapshot, and always the last (default 1)")
    args = parser.parse_args()
    with h5py.File(args.out + "/case.h5", "r") as case:
        dx = float(case.attrs["dx"])
    for f in snapshot_files(args.out, args.every):
        with h5py.File(f, "r") as s:
            zeta, surface = s["zeta"][:], s["free_surface"][:]
            # Snapshots are float32: allow their rounding above the clamp height.
            on_bed = zeta <= 0.1 * dx * (1 + 1e-5)
            print(f"{s.attrs['time']:.3f} {int(on_bed.sum())} {int((on_bed & (surface == 1)).sum())}")


if __name__ == "__main__":
    main()
