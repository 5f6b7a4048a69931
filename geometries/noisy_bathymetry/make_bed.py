#!/usr/bin/python3
"""Writes bed.csv: a real-world-style surveyed profile, 10 m long with a point every 2 mm (5001
points): a bed sloping 1 % down to the right, two bars (0.12 m at x = 5 m, 0.08 m at x = 7.5 m),
ripples of 1 cm amplitude and 0.3 m wavelength, and survey noise of 5 mm standard deviation
(numpy default_rng(7): every run writes the same file).
Usage: make_bed.py                 write bed.csv next to this script
       make_bed.py --error OUT     for a preprocess output OUT/bottom.csv: RMS and max of
                                   h - noise-free bed over 0 <= x <= 10, and max |h'|"""
import os
import sys

import numpy as np


def true_bed(x):
    return (0.1 - 0.01 * x + 0.12 * np.exp(-((x - 5.0) / 0.6) ** 2)
            + 0.08 * np.exp(-((x - 7.5) / 0.4) ** 2) + 0.01 * np.sin(2 * np.pi * x / 0.3))


if len(sys.argv) > 2 and sys.argv[1] == "--error":
    d = np.genfromtxt(sys.argv[2] + "/bottom.csv", delimiter=",", names=True)
    inside = (d["x"] >= 0) & (d["x"] <= 10)
    err = (d["h"] - true_bed(d["x"]))[inside]
    print(f"|h - noise-free bed|: rms {np.sqrt(np.mean(err ** 2)) * 1000:.1f} mm, "
          f"max {np.abs(err).max() * 1000:.1f} mm; max |h'| {np.abs(d['dh'][inside]).max():.3f}")
    sys.exit(0)

x = np.round(np.arange(0.0, 10.0 + 1e-9, 0.002), 3)
z = true_bed(x) + np.random.default_rng(7).normal(0.0, 0.005, x.size)
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "bed.csv"), "w") as f:
    f.write("# synthetic survey with 5 mm noise, written by make_bed.py\nx,z\n")
    for a, b in zip(x, z):
        f.write(f"{a:.3f},{b:.4f}\n")
