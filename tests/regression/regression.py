#!/usr/bin/python3
"""Regression tests with stored results: run the three commands on a small case and compare
what they write with tests/regression/<case>/results.json.

    regression.py check BIN_DIR CASE     exit 0 if every quantity is within its tolerance, else
                                         print each one that is not and exit 1
    regression.py refresh BIN_DIR CASE   run the case and rewrite its results.json

CASE is one of dam_break_flat, lid_driven_cavity, still_water_bump. BIN_DIR holds
bfsph-preprocess, bfsph-solve and bfsph-postprocess.

The other tests hold results to physical bounds (a front that moved, an RMSE below 0.15), which
a small change of the scheme passes; these hold them to what the scheme gave when the file was
written, tightly enough (tolerances below) that such a change fails. So refresh only when a
change of results is intended, never to make a failing check pass without knowing why it
failed: run `check` first and keep its output, refresh, and put the before/after of the
quantities that moved (and why they should) in the commit message (tests/regression/README.md).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "python"))
import bfsph  # noqa: E402

# A probe or gauge has to be in the case before the preprocess (none can be added by --set), and
# the still-water case has none: its copy gets these, so that its hydrostatic pressure (what a
# change of g or of the pressure's boundary value moves) is in the results.
STILL_WATER_INSTRUMENTS = """
[[gauge]]
name = "flat"
x = 0.4

[[gauge]]
name = "crest"
x = 1.0

[[probe]]
name = "flat"
x = 0.4
y = 0.15

[[probe]]
name = "flank"
x = 0.86
y = 0.2

[[probe]]
name = "crest"
x = 1.0
y = 0.2
"""

# Tolerance of a quantity: |new - stored| <= rel * max|stored series| + abs, element by element.
# Taking rel of the series' largest magnitude rather than of each element keeps the values near
# zero (the first steps' work, the energy change at t = 0) from demanding round-off agreement.
# A rerun on one thread is bit-identical, but not a build with FMA contraction or a first step
# changed by 1e-12: a PPE solve then stops one iteration sooner or later, which moves the series
# by up to 1.4e-7 of their scale, and the three small, differenced ones in NOISY by up to 1.8e-6
# (README.md here). Each tolerance is at least 50 times what those moved (still water: 10), and
# the smallest scheme change tried (shifting coefficient 2 -> 1.99) moves the energy series of
# the flows by 1e-3, a hundred times the tolerance.
DEFAULT_REL = 1e-5
NOISY_REL = 1e-4
NOISY = ("viscous_work", "interior_density_drift", "cavity_kinetic_energy_change_last_tenth")
# Counts are exact, except the PPE's iterations (the flips above: up to 8 in 9 000).
COUNTS = ("step", "steps", "ppe_iterations", "wall_corrections", "bed_contacts", "collisions",
          "ppe_rows_replaced", "viscous_rows_limited", "reorderings")
PPE_ITERATIONS = (0.01, 2)

CASES = {
    # L = 0.146 m, so dx = 0.0073 m is L/dx = 20; 0.2 s is the collapse and the run-up along
    # the bed (front at 3 L), before the impact on the far wall, in 3 s of one core.
    "dam_break_flat": dict(
        geometry="dam_break_flat",
        sets=["particles.dx=0.0073", "time.end=0.2", "time.output_interval=0.01"],
        tolerances={}),
    # L = 1 m, L/dx = 16; the first 5 s of the spin-up (steady only by 20-30 s), in 3 s.
    "lid_driven_cavity": dict(
        geometry="lid_driven_cavity",
        sets=["particles.dx=0.0625", "time.end=5.0", "time.output_interval=0.5"],
        tolerances={}),
    # dx = 0.02 m as the case sets it; 2 s at rest.
    "still_water_bump": dict(
        geometry="still_water_bump",
        sets=["time.end=2.0", "time.output_interval=0.2"],
        append=STILL_WATER_INSTRUMENTS,
        # At rest the velocities, the energy change and the works are round-off (1e-11 m/s,
        # 1e-11 E(0)), which another build redraws entirely: they are held to 1e-6 of the case's
        # own scales instead (sqrt(gH) = 1.7 m/s, E(0) = 871 J/m), as the two-minute still-water
        # test holds them. The warm-started PPE meets its tolerance in 0 or 1 iterations as that
        # round-off decides, and the interior density drift jumps by 0.5 % when a surface flag
        # flips with it.
        tolerances={
            "energy_relative_change": (0, 1e-6),
            "pressure_work": (0, 1e-3), "shifting_work": (0, 1e-3), "viscous_work": (0, 1e-3),
            "collision_work": (0, 1e-3), "bed_contact_work": (0, 1e-3),
            "wall_clamp_work": (0, 1e-3),
            "probe_flat_u_m_s": (0, 1e-6), "probe_flat_v_m_s": (0, 1e-6),
            "probe_flank_u_m_s": (0, 1e-6), "probe_flank_v_m_s": (0, 1e-6),
            "probe_crest_u_m_s": (0, 1e-6), "probe_crest_v_m_s": (0, 1e-6),
            "ppe_iterations": (0.1, 5),
            "interior_density_drift": (0.05, 0),
        }),
}

WORKS = ("pressure_work", "shifting_work", "viscous_work", "collision_work", "bed_contact_work",
         "wall_clamp_work")
DEVICES = ("wall_corrections", "bed_contacts", "collisions", "ppe_rows_replaced",
           "viscous_rows_limited", "reorderings")


def stored_path(case):
    return os.path.join(ROOT, "tests", "regression", case, "results.json")


def run_commands(bin_dir, case, work, extra_sets=(), threads=1):
    """Preprocess, solve and postprocess `case` in `work`; returns the run folder."""
    spec = CASES[case]
    source = os.path.join(ROOT, "geometries", spec["geometry"])
    case_file = os.path.join(source, "case.toml")
    if "append" in spec:
        copy = os.path.join(work, "case")
        shutil.copytree(source, copy)
        case_file = os.path.join(copy, "case.toml")
        with open(case_file, "a") as f:
            f.write(spec["append"])
    out = os.path.join(work, "out")
    sets = [a for s in list(spec["sets"]) + list(extra_sets) for a in ("--set", s)]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    for cmd in ([os.path.join(bin_dir, "bfsph-preprocess"), case_file, *sets, "-o", out],
                [os.path.join(bin_dir, "bfsph-solve"), out, "--threads", str(threads), "--quiet"],
                [os.path.join(bin_dir, "bfsph-postprocess"), out, "--no-plots"]):
        r = subprocess.run(cmd, capture_output=True, text=True, env=env)
        if r.returncode != 0:
            raise RuntimeError(f"{os.path.basename(cmd[0])} exited {r.returncode}:\n"
                               f"{r.stdout}{r.stderr}")
    return out


def csv_columns(path):
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="", comments="#")
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def extract(case, out):
    """The stored quantities of a run folder: series with one value per snapshot, and scalars."""
    run = bfsph.Run(out)
    if run.status != "completed":
        raise RuntimeError(f"the run's status is {run.status!r}, not completed")
    log, monitors = run.log, run.monitors
    n = len(log.step)
    if not np.array_equal(log.step, np.arange(1, n + 1)):
        raise RuntimeError("run.h5 /log is not one row per step from step 1")
    times, steps = [], []
    for path in run.snapshot_files():
        s = bfsph.Snapshot.read(path)
        times.append(s.time)
        steps.append(s.step)
    steps = np.array(steps)
    # Row s - 1 is step s, the step that ends at the snapshot; the energy monitor records E as
    # the guard saw it at that step's start (so the last snapshot has a row too).
    row = np.maximum(steps - 1, 0)
    series = {"t_s": times, "step": steps.tolist()}
    series["ppe_iterations"] = [int(log.ppe_iterations[:s].sum()) for s in steps]
    energy, devices = monitors["energy"], monitors["devices"]
    # The cavity starts at rest without gravity: E(0) = 0 and the relative change is NaN.
    if np.isfinite(energy["relative_change"]).all():
        series["energy_relative_change"] = energy["relative_change"][row].tolist()
    series["interior_density_drift"] = energy["interior_density_drift"][row].tolist()
    for name in WORKS:
        series[name] = [float(energy[name][:s].sum()) for s in steps]
    for name in DEVICES:
        series[name] = [int(devices[name][:s].sum()) for s in steps]
    scalars = {"steps": n, "ppe_iterations": int(log.ppe_iterations.sum())}

    if case == "dam_break_flat":
        front = csv_columns(os.path.join(out, "front.csv"))
        if not np.allclose(front["t_s"], times, rtol=0, atol=1e-9):
            raise RuntimeError("front.csv is not one row per snapshot")
        series["front_m"] = front["front_m"].tolist()
    elif case == "lid_driven_cavity":
        ke = csv_columns(os.path.join(out, "cavity_energy.csv"))
        series["kinetic_energy_m4_per_s2"] = ke["kinetic_energy_m4_per_s2"].tolist()
        with open(os.path.join(out, "summary.json")) as f:
            cavity = json.load(f)["cavity"]
        for key in ("u_rmse", "v_rmse", "kinetic_energy_m4_per_s2",
                    "kinetic_energy_change_last_tenth"):
            scalars["cavity_" + key] = cavity[key]
    elif case == "still_water_bump":
        for name, table in (("gauge", "gauges.csv"), ("probe", "probes.csv")):
            columns = csv_columns(os.path.join(out, table))
            for column, values in columns.items():
                if column != "t_s":
                    series[f"{name}_{column}"] = values.tolist()
    return {"series": series, "scalars": scalars}


def tolerance(case, name, stored):
    """Allowed |new - stored| per element of `stored` (a list)."""
    tolerances = CASES[case]["tolerances"]
    if name in tolerances:
        rel, abs_ = tolerances[name]
    elif name == "ppe_iterations":
        rel, abs_ = PPE_ITERATIONS
    elif name in COUNTS:
        rel, abs_ = 0.0, 0.0
    else:
        rel, abs_ = (NOISY_REL if name in NOISY else DEFAULT_REL), 0.0
    if name in COUNTS:
        # Cumulative counts: a fraction of each value, not of the last (largest) one.
        return [rel * abs(v) + abs_ for v in stored]
    scale = max((abs(v) for v in stored), default=0.0)
    return [rel * scale + abs_ for v in stored]


def compare(case, stored, new):
    """One line per quantity that differs from the stored one; [] when all agree."""
    failures = []
    times = stored["series"].get("t_s", [])
    for kind in ("series", "scalars"):
        old_q, new_q = stored[kind], new[kind]
        for name in sorted(set(old_q) | set(new_q)):
            if name not in new_q:
                failures.append(f"{name}: stored but no longer produced")
                continue
            if name not in old_q:
                failures.append(f"{name}: produced but not stored (refresh to add it)")
                continue
            old = old_q[name] if kind == "series" else [old_q[name]]
            now = new_q[name] if kind == "series" else [new_q[name]]
            if len(old) != len(now):
                failures.append(f"{name}: {len(now)} values, {len(old)} stored")
                continue
            tol = tolerance(case, name, old)
            bad = [k for k in range(len(old)) if not abs(now[k] - old[k]) <= tol[k]]
            if not bad:
                continue
            worst = max(bad, key=lambda k: abs(now[k] - old[k]) / tol[k] if tol[k] else np.inf)
            where = f"[t = {times[worst]:g} s]" if kind == "series" else ""
            failures.append(
                f"{name}{where}: stored {old[worst]:.10g}, new {now[worst]:.10g}, "
                f"tolerance {tol[worst]:.3g}"
                + (f" ({len(bad)} of {len(old)} values outside; first at t = {times[bad[0]]:g} s)"
                   if kind == "series" else ""))
    return failures


def rounded(value):
    # Ten significant digits: a thousand times finer than the tightest tolerance, a few KB a case.
    return value if isinstance(value, int) else float(f"{value:.10g}")


def write_results(case, results):
    spec = CASES[case]
    lines = ["{", f'  "case": {json.dumps(case)},',
             f'  "preprocess_sets": {json.dumps(spec["sets"])},',
             '  "solve": "--threads 1",', '  "series": {']
    items = list(results["series"].items())
    for k, (name, values) in enumerate(items):
        comma = "," if k + 1 < len(items) else ""
        lines.append(f'    {json.dumps(name)}: {json.dumps([rounded(v) for v in values])}{comma}')
    lines.append("  },")
    lines.append('  "scalars": {')
    items = list(results["scalars"].items())
    for k, (name, value) in enumerate(items):
        comma = "," if k + 1 < len(items) else ""
        lines.append(f'    {json.dumps(name)}: {json.dumps(rounded(value))}{comma}')
    lines += ["  }", "}"]
    path = stored_path(case)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)
    return path


def rounded_results(results):
    return {kind: {name: ([rounded(v) for v in values] if kind == "series" else rounded(values))
                   for name, values in results[kind].items()} for kind in results}


def main(argv):
    if len(argv) != 4 or argv[1] not in ("check", "refresh") or argv[3] not in CASES:
        print(f"usage: {os.path.basename(argv[0])} check|refresh BIN_DIR CASE  "
              f"(CASE: {', '.join(CASES)})", file=sys.stderr)
        return 2
    mode, bin_dir, case = argv[1:]
    with tempfile.TemporaryDirectory(prefix=f"regression-{case}-") as work:
        try:
            results = extract(case, run_commands(bin_dir, case, work))
        except (RuntimeError, OSError, KeyError) as e:
            print(f"{case}: {e}", file=sys.stderr)
            return 1
    if mode == "refresh":
        print(f"{case}: wrote {os.path.relpath(write_results(case, results), ROOT)}")
        return 0
    path = stored_path(case)
    if not os.path.isfile(path):
        print(f"{case}: no stored results ({os.path.relpath(path, ROOT)}); run refresh",
              file=sys.stderr)
        return 1
    with open(path) as f:
        stored = json.load(f)
    failures = compare(case, stored, rounded_results(results))
    for line in failures:
        print(f"{case}: {line}")
    if failures:
        print(f"{case}: {len(failures)} quantities differ from {os.path.relpath(path, ROOT)}")
        return 1
    n = sum(len(v) for v in stored["series"].values()) + len(stored["scalars"])
    print(f"{case}: {n} stored values agree")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
