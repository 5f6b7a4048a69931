#!/usr/bin/python3
"""Candidates per particle that the neighbour build tests: the particles in the 3 × 3 cells (of
the support's size) around each particle, counted from a checkpoint or snapshot's ξ, ζ — the
work of NeighbourList::build, whatever the flow's order in memory.

  cell_candidates.py FILE.h5 [SUPPORT_M]   (support default 0.06 m: dx = 0.02 m, 3 dx)"""
import sys

import h5py
import numpy as np


def dataset(f, name):
    found = []
    f.visit(lambda n: found.append(n) if n == name or n.endswith("/" + name) else None)
    if not found:
        raise KeyError(f"{f.filename}: no dataset {name}")
    return f[found[0]][()]


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    support = float(argv[2]) if len(argv) == 3 else 0.06
    with h5py.File(argv[1], "r") as f:
        xi, zeta = dataset(f, "xi"), dataset(f, "zeta")
    cx = ((xi - xi.min()) / support).astype(int)
    cz = ((zeta - zeta.min()) / support).astype(int)
    grid = np.zeros((cz.max() + 3, cx.max() + 3), dtype=np.int64)
    np.add.at(grid, (cz + 1, cx + 1), 1)
    around = sum(np.roll(np.roll(grid, a, 0), b, 1) for a in (-1, 0, 1) for b in (-1, 0, 1))
    print(f"{argv[1]}: {xi.size} particles, {around[cz + 1, cx + 1].sum() / xi.size:.1f} "
          "candidates per particle")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
