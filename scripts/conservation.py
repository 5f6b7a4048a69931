#!/usr/bin/python3
"""Energy and volume of a run, for the robustness checks of the hard cases (issue #7):
E = sum_i m_i (|u_i|^2 / 2 + g (y_i - y_ref)), m_i = rho V_i with the fluid particle volumes of
case.h5 (constant: the Jacobian is 1), y_ref the lowest bed point, against E(0); and the fluid
particle count. Prints one line per snapshot (every `every`) and a verdict line:
  max (E - E0)/E0 over the run (target <= +1 %), particles lost.
Usage: conservation.py OUT [every=10]"""
import re, sys
import h5py, numpy as np

from snapshots import snapshot_files

out = sys.argv[1]
every = int(sys.argv[2]) if len(sys.argv) > 2 else 10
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
files = snapshot_files(out)
if not files:
    sys.exit(f"conservation: no snapshots in {out}/snapshots")
e0, worst, n0 = None, -np.inf, None
print("t_s kinetic_J_per_m potential_J_per_m total_rel_change fluid_particles")
for k, f in enumerate(files):
    with h5py.File(f, "r") as s:
        v = np.array([volume_of[i] for i in s["id"][:].tolist()])
        m = rho * v
        ek = float(0.5 * (m * (s["u"][:] ** 2 + s["v"][:] ** 2)).sum())
        ep = float((m * g * (s["y"][:] - y_ref)).sum())
        t, n = float(s.attrs["time"]), len(v)
    if e0 is None:
        e0, n0 = ek + ep, n
    rel = (ek + ep - e0) / e0
    worst = max(worst, rel)
    if k % every == 0 or k == len(files) - 1:
        print(f"{t:.3f} {ek:.4g} {ep:.6g} {rel:+.4%} {n}")
print(f"max energy change {worst:+.3%} (target <= +1 %), fluid particles {n0} -> {n}")
