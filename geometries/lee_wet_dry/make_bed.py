#!/usr/bin/python3
"""Writes bed.csv: a smooth sill h = 0.2 exp(-((x - 1.5)/0.3)^2) m in a 3 m tank, one point every
2 cm (steepest flank slope 0.57 at x = 1.5 -+ 0.21 m)."""
import os
import numpy as np

x = np.round(np.arange(0.0, 3.0 + 1e-9, 0.02), 2)
h = 0.2 * np.exp(-((x - 1.5) / 0.3) ** 2)
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "bed.csv"), "w") as f:
    f.write("# smooth sill, written by make_bed.py\nx,z\n")
    for a, b in zip(x, h):
        f.write(f"{a:.2f},{b:.6f}\n")
