#!/usr/bin/python3
"""Fluid particles held at the bed by the motion clamp (zeta <= 0.1 dx), per snapshot: the
diagnostic behind the CADAM README's lead on the bore blow-up.
Usage: bed_pileup.py OUT [every=1]  -> time, particles at the bed, of them flagged surface"""
import sys
import h5py, numpy as np

from snapshots import snapshot_files

out = sys.argv[1]
every = int(sys.argv[2]) if len(sys.argv) > 2 else 1
with h5py.File(out + "/case.h5", "r") as case:
    dx = float(case.attrs["dx"])
for f in snapshot_files(out, every):
    with h5py.File(f, "r") as s:
        zeta, surface = s["zeta"][:], s["free_surface"][:]
        # Snapshots are float32: allow their rounding above the clamp height.
        on_bed = zeta <= 0.1 * dx * (1 + 1e-5)
        print(f"{s.attrs['time']:.3f} {int(on_bed.sum())} {int((on_bed & (surface == 1)).sum())}")
