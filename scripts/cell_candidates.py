#!/usr/bin/python3
"""Candidates per particle that the neighbour build tests: the particles in the 3 × 3 cells (of
the support's size) around each particle, counted from a checkpoint or snapshot's ξ, ζ — the
work of NeighbourList::build, whatever the flow's order in memory.
Usage: cell_candidates.py FILE.h5 [SUPPORT_M]   (support default 0.06 m: dx = 0.02 m, 3 dx)"""
import argparse
import sys

import h5py
import numpy as np


def dataset(f, name):
    found = []
    f.visit(lambda n: found.append(n) if n == name or n.endswith("/" + name) else None)
    if not found:
        raise KeyError(f"{f.filename}: no dataset {name}")
    return f[found[0]][()]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\nUsage")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", metavar="FILE.h5",
                        help="a checkpoint or snapshot (datasets xi and zeta, at any depth)")
    parser.add_argument("support", metavar="SUPPORT_M", nargs="?", type=float, default=0.06,
                        help="the kernel support and cell size [m] (default 0.06: dx = 0.02 m, "
                             "3 dx)")
    args = parser.parse_args(argv)
    support = args.support
    with h5py.File(args.file, "r") as f:
        xi, zeta = dataset(f, "xi"), dataset(f, "zeta")
    cx = ((xi - xi.min()) / support).astype(int)
    cz = ((zeta - zeta.min()) / support).astype(int)
    grid = np.zeros((cz.max() + 3, cx.max() + 3), dtype=np.int64)
    np.add.at(grid, (cz + 1, cx + 1), 1)
    around = sum(np.roll(np.roll(grid, a, 0), b, 1) for a in (-1, 0, 1) for b in (-1, 0, 1))
    print(f"{args.file}: {xi.size} particles, {around[cz + 1, cx + 1].sum() / xi.size:.1f} "
          "candidates per particle")
    return 0


if __name__ == "__main__":
    sys.exit(main())
