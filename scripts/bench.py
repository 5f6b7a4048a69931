#!/usr/bin/python3
"""Solver performance benchmark: `make bench` -> reports/performance.{md,json}.

For each size (case, dx) of SIZES:
  1. bfsph-preprocess the case at that dx (snapshots and timed checkpoints switched off, so no
     output falls inside the measured window);
  2. a warm-up run of W steps on all cores (its checkpoint is the common starting state);
  3. two restarts from that checkpoint, N steps each, with 1 thread and with all cores, under
     /usr/bin/time -v. A restarted process's timers (run.h5 /timing) and per-step log (/log)
     cover only its own N steps, so the warm-up steps are excluded, and both thread counts
     time the same physical steps (the restart is bit-identical).
Then, at SOLVER_SIZES, the same N steps for every solver in SOLVERS and tolerance in TOLERANCES
(all cores, restarted from the same warm-up checkpoint), and optionally (--profile) a perf profile.

Every number in the report is computed here from the files the runs write; nothing is typed in.
"""
from __future__ import annotations

import argparse
import datetime as _dt
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# (case in geometries/, dx [m], warm-up steps W, measured steps N). Fewer steps at larger sizes
# keep the whole `make bench` near 20 minutes on a quiet 2-core machine.
# N = 4: the default solver builds a multigrid hierarchy every 4 steps (ppe.amg_reuse_steps), and
# the window must hold its share of builds.
SIZES = [
    ("bench_basin", 0.08, 2, 4),
    ("cadam_bump", 0.04, 2, 4),
    ("cadam_bump", 0.02, 2, 4),
    ("bench_basin", 0.04, 2, 4),
    ("cadam_bump", 0.01, 1, 4),
    ("bench_basin", 0.02, 1, 4),
    ("bench_basin", 0.01, 1, 4),
]
QUICK_SIZES = [("bench_basin", 0.08, 1, 2), ("cadam_bump", 0.04, 1, 2), ("cadam_bump", 0.02, 1, 1)]

# PPE solver comparison at these sizes (each must be in the size list). SOLVERS = None: every
# ppe.solver choice that `bfsph-preprocess --list-parameters` names (so a solver added to
# common/src/case_config.cpp is benchmarked without editing this file); or a list, or --solvers.
SOLVERS = None
# Settings of a solver measured as extra rows: "name+key=value" is ppe.solver = name with
# ppe.key = value (a variant whose solver is not among the choices is left out).
SOLVER_VARIANTS = ["bicgstab_amg+amg_reuse_steps=1"]  # the default keeps a hierarchy 4 steps
KNOWN_SOLVERS = ["bicgstab_ilut", "bicgstab_diagonal", "umfpack"]  # if the listing cannot be read
TOLERANCES = [1e-8, 1e-6]
SOLVER_SIZES = [("cadam_bump", 0.04), ("cadam_bump", 0.02), ("cadam_bump", 0.01)]
# Sizes where only some solvers are measured (the direct and threshold-ILU solves would take
# minutes per step at 10^6): (case, dx, solvers, tolerances).
SOLVER_SIZES_SOME = [("bench_basin", 0.01, ["bicgstab_amg", "bicgstab_amg+amg_reuse_steps=1"],
                      [1e-8])]
QUICK_SOLVER_SIZES = [("cadam_bump", 0.04)]

# Saved results of an older measurement method are not reused.
METHOD = "restart-1+N-steps-2..N+1"  # with --repeat, the fastest of the repeats

PHASES = ["neighbours", "operators", "ppe_assembly", "ppe_solve", "shifting", "output", "other"]
COMPUTE_PHASES = ["neighbours", "operators", "ppe_assembly", "ppe_solve", "shifting", "other"]

# Settings applied to every benchmark case: no snapshot and no timed checkpoint inside a run.
COMMON_SETS = ["time.output_interval=100000", "time.checkpoint_interval=1000000"]


# ---- parsing (tested by tests/scripts/test_bench.py) ----------------------------------------

def parse_max_rss_bytes(time_v_text: str) -> int:
    """'Maximum resident set size (kbytes): N' of GNU time -v, in bytes."""
    m = re.search(r"Maximum resident set size \(kbytes\):\s*(\d+)", time_v_text)
    if not m:
        raise ValueError("no 'Maximum resident set size' line in the /usr/bin/time -v output")
    return int(m.group(1)) * 1024


def parse_particle_counts(preprocess_output: str) -> dict:
    """'particles: 8055 fluid, 1026 wall, 2070 dummy; ...' of bfsph-preprocess."""
    m = re.search(r"particles:\s*(\d+) fluid,\s*(\d+) wall,\s*(\d+) dummy", preprocess_output)
    if not m:
        raise ValueError("no 'particles: N fluid, N wall, N dummy' line in the preprocessor output")
    fluid, wall, dummy = (int(g) for g in m.groups())
    return {"fluid": fluid, "wall": wall, "dummy": dummy, "total": fluid + wall + dummy}


def parameter_match(list_parameters_output: str, section: str, pattern: str):
    """The regex match of `pattern` on the first line of [section] in `bfsph-preprocess
    --list-parameters` it matches ('[section] ...' heads each section), or None."""
    current = None
    for line in list_parameters_output.splitlines():
        m = re.match(r"\[(\w+)\]", line)
        if m:
            current = m.group(1)
            continue
        m = re.match(pattern, line)
        if current == section and m:
            return m
    return None


def parse_solver_choices(list_parameters_output: str, default: bool = False):
    """The ppe.solver choices: '  solver  (one of a | b | c, default "a")'; with default=True
    the default."""
    m = parameter_match(list_parameters_output, "ppe",
                        r'\s+solver\s+\(one of ([^,]*), default "([^"]*)"')
    if m is None:
        raise ValueError("no ppe.solver choices in the --list-parameters output")
    if default:
        return m.group(2)
    return [c.strip() for c in m.group(1).split("|") if c.strip()]


def parse_integer_default(list_parameters_output: str, section: str, key: str) -> int:
    """The default of an integer parameter: '  key  (integer in [a, b], default n)'."""
    m = parameter_match(list_parameters_output, section,
                        rf"\s+{re.escape(key)}\s+\(integer in [^,]*, [^,]*, default (-?\d+)\)")
    if m is None:
        raise ValueError(f"no integer {section}.{key} in the --list-parameters output")
    return int(m.group(1))


def phase_seconds(names_text: str, seconds) -> dict:
    """run.h5 /timing/names (one name a line) and /timing/seconds as a dict."""
    names = [n for n in names_text.splitlines() if n.strip()]
    seconds = [float(s) for s in seconds]
    if len(names) != len(seconds):
        raise ValueError(f"{len(names)} timing names but {len(seconds)} times")
    return dict(zip(names, seconds))


def h5_text(value) -> str:
    """An HDF5 string attribute or dataset as h5py returns it (bytes or str) as str."""
    return value.decode() if isinstance(value, bytes) else str(value)


def parse_perf_report(text: str, top: int = 15) -> list:
    """Top rows of `perf report --stdio --no-children` ('  12.34%  cmd  dso  [.] symbol')."""
    rows = []
    for line in text.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+(?:\S+\s+)*?(\S+)\s+\[[.k]\]\s+(.*\S)", line)
        if m:
            rows.append({"percent": float(m.group(1)), "dso": m.group(2),
                         "symbol": re.sub(r"\s+-\s+-$", "", m.group(3))})
        if len(rows) >= top:
            break
    return rows


def parse_perf_children(text: str, top: int = 20, keep=("bfsph::", "Eigen::")) -> list:
    """Rows of `perf report --stdio --children --sort symbol` ('  31.87%  24.87%  [.] symbol')
    whose symbol contains one of `keep` (the solver's own functions and Eigen's), or the page
    fault entry, by inclusive share."""
    rows = []
    for line in text.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+([\d.]+)%\s+\[[.k]\]\s+(.*?)(?:\s+-\s+-)?\s*$", line)
        if not m:
            continue
        sym = m.group(3)
        if any(k in sym for k in keep) or sym == "asm_exc_page_fault":
            rows.append({"children": float(m.group(1)), "self": float(m.group(2)), "symbol": sym})
        if len(rows) >= top:
            break
    return rows


# ---- running ---------------------------------------------------------------------------------

def log(msg: str) -> None:
    print(f"bench [{time.strftime('%H:%M:%S')}]: {msg}", file=sys.stderr, flush=True)


def run(cmd, cwd=ROOT, check=True, env=None) -> subprocess.CompletedProcess:
    r = subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True, env=env)
    if check and r.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    return r


def method_of(size_result: dict) -> str:
    """The measurement method of a saved size result (results saved before the field existed:
    from the shape of what the difference of two restarts stores)."""
    if "method" in size_result:
        return size_result["method"]
    first = next(iter(size_result["runs"].values()))
    return "restart-1-vs-1+N" if isinstance(first.get("process_seconds"), list) else "restart-N"


def saved_repeats(result: dict) -> int:
    """How many times a saved size result (each thread count's runs) or solver row was repeated,
    as recorded with it; 1 when it records none (sizes saved before --repeat existed, solver rows
    saved before they recorded it, failed rows), so those are measured again under --repeat > 1.
    Reused only when it equals this run's --repeat."""
    if "runs" in result:
        return min((m.get("repeats", 1) for m in result["runs"].values()), default=1)
    return result.get("repeats", 1)


def utc_now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M")


def rel(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(ROOT))
    except ValueError:
        return str(path)


def fmt_dx(dx: float) -> str:
    return f"{dx:g}"


def preprocess(args, case: str, dx: float, out: Path, extra_sets=()) -> dict:
    """Preprocesses into out/ (unless out/case.h5 is newer than the case and the binary)."""
    stamp = out / "preprocess.txt"
    case_dir = ROOT / "geometries" / case
    sets = [f"particles.dx={fmt_dx(dx)}", *COMMON_SETS, *extra_sets]
    newest_input = max([p.stat().st_mtime for p in case_dir.iterdir()] +
                       [(args.bin / "bfsph-preprocess").stat().st_mtime])
    key = json.dumps(sets)
    if not (stamp.exists() and (out / "case.h5").exists() and stamp.stat().st_mtime > newest_input
            and stamp.read_text().startswith(key + "\n")):
        if out.exists():
            shutil.rmtree(out)
        cmd = [args.bin / "bfsph-preprocess", case_dir / "case.toml", "-o", out]
        for s in sets:
            cmd += ["--set", s]
        r = run(cmd)
        stamp.write_text(key + "\n" + r.stdout + r.stderr)
    return parse_particle_counts(stamp.read_text())


def read_run(run_dir: Path, last_steps: int | None = None) -> dict:
    """The run file's figures; with last_steps, only that many final steps of the per-step log
    (a restart's run.h5 carries the whole log since step 0, from the checkpoint)."""
    import h5py
    import numpy as np
    with h5py.File(run_dir / "run.h5", "r") as f:
        names = h5_text(f["timing/names"][()])
        status = h5_text(f.attrs["status"])
        ph = phase_seconds(names, f["timing/seconds"][()])
        dt = np.asarray(f["log/dt"][()], dtype=float)
        it = np.asarray(f["log/ppe_iterations"][()], dtype=float)
        res = np.asarray(f["log/ppe_residual"][()], dtype=float)
        if last_steps is not None and dt.size > last_steps:
            dt, it, res = dt[-last_steps:], it[-last_steps:], res[-last_steps:]
        peak = {}
        if "timing/peak_raise_bytes" in f:  # which phase raised the process's peak memory
            raises = [int(v) for v in f["timing/peak_raise_bytes"][()]]
            peak = {"peak_rss_start_bytes": int(f["timing/peak_rss_start_bytes"][0]),
                    "peak_raise_bytes": dict(zip(names.splitlines(), raises))}
        steps = {}
        if "timing/step_wall_seconds" in f:  # this process's steps, one by one
            steps = {"step_wall_seconds": [float(v) for v in f["timing/step_wall_seconds"][()]],
                     "step_phase_seconds": {k: [float(v) for v in f[f"timing/step_seconds/{k}"][()]]
                                            for k in names.splitlines()}}
        return {
            **peak,
            **steps,
            "status": status,
            "wall_seconds": float(f.attrs["wall_seconds"]),
            "steps_logged": int(dt.size),
            "phases": ph,
            "dt_mean": float(dt.mean()) if dt.size else float("nan"),
            "ppe_iterations_mean": float(it.mean()) if it.size else float("nan"),
            "ppe_iterations_max": int(it.max()) if it.size else 0,
            "ppe_residual_max": float(res.max()) if res.size else float("nan"),
            "end_time": float(f.attrs["end_time"]),
            "log_dt": dt.tolist(), "log_ppe_iterations": it.tolist(),
            "log_ppe_residual": res.tolist(),
        }


def solve(args, case_dir: Path, run_dir: Path, threads: int, steps: int, restart_from: Path | None,
          perf_data: Path | None = None, perf_delay_ms: int = 0) -> dict:
    """One bfsph-solve run in run_dir (case.h5 linked from case_dir) under /usr/bin/time -v."""
    if run_dir.exists():
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    (run_dir / "case.h5").symlink_to((case_dir / "case.h5").resolve())
    cmd = [args.bin / "bfsph-solve", run_dir, "--threads", threads, "--max-steps", steps, "--quiet"]
    if restart_from is not None:
        shutil.copy(restart_from / "checkpoint.h5", run_dir / "checkpoint.h5")
        shutil.copy(restart_from / "run.h5", run_dir / "run.h5")
        cmd.append("--restart")
    if perf_data is not None:
        cmd = ["perf", "record", "-F", "200", "--call-graph", "dwarf,16384", "-D", perf_delay_ms,
               "-o", perf_data, "--", *cmd]
    time_file = run_dir / "time-v.txt"
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    t0 = time.monotonic()
    r = run(["/usr/bin/time", "-v", "-o", time_file, *cmd], check=False, env=env)
    elapsed = time.monotonic() - t0
    (run_dir / "solve.stdout").write_text(r.stdout + r.stderr)
    out = {"threads": threads, "steps": steps, "exit_code": r.returncode,
           "process_seconds": elapsed}
    if time_file.exists():
        out["max_rss_bytes"] = parse_max_rss_bytes(time_file.read_text())
    if r.returncode != 0:
        lines = [l for l in (r.stderr or "").splitlines() if l.strip()]
        out["error"] = lines[-1] if lines else f"exit {r.returncode}"
        return out
    out.update(read_run(run_dir, steps if restart_from is not None else None))
    if out["steps_logged"] != steps:
        raise RuntimeError(f"{run_dir}: logged {out['steps_logged']} steps, expected {steps}")
    return out


def later_steps(m: dict, skip: int = 1) -> dict:
    """Per-step figures of one restart of 1 + N steps from its own per-step timers (run.h5
    /timing/step_seconds, /timing/step_wall_seconds): the means over its steps after the first
    `skip`, so that the first step of a process (it allocates and first touches every buffer, and
    costs up to twice a later one, by a varying amount) is left out of the figures rather than
    subtracted with its noise. Per-step logs (dt, PPE iterations) are the same steps."""
    wall = m["step_wall_seconds"][skip:]
    n = len(wall)
    if n <= 0:
        raise ValueError("later_steps: the run has no step after the ones skipped")
    zeros = [0.0] * (n + skip)  # a phase the run did not name took no time
    series = {k: m["step_phase_seconds"].get(k, zeros) for k in PHASES if k != "other"}
    phases = {k: sum(v[skip:]) / n for k, v in series.items()}
    phases["other"] = sum(w - sum(v[skip + i] for v in series.values())
                          for i, w in enumerate(wall)) / n
    output = series["output"]
    compute = sum(w - output[skip + i] for i, w in enumerate(wall)) / n
    dt, it, res = (m[k][skip:] for k in ("log_dt", "log_ppe_iterations", "log_ppe_residual"))
    closing = m["phases"].get("output", 0.0) - sum(output)  # the checkpoint after the last step
    first = m["process_seconds"] - sum(wall) - closing  # start-up to the end of the first step(s)
    return {"threads": m["threads"], "steps": n, "exit_code": 0,
            "phases_per_step": phases, "seconds_per_step": compute,
            "checkpoint_seconds": closing,
            "dt_mean": sum(dt) / len(dt), "ppe_iterations_mean": sum(it) / len(it),
            "ppe_iterations_max": int(max(it)), "ppe_residual_max": max(res),
            "max_rss_bytes": m.get("max_rss_bytes", 0),
            **{k: m[k] for k in ("peak_rss_start_bytes", "peak_raise_bytes") if k in m},
            "first_steps_process_seconds": first,
            "process_seconds": m["process_seconds"], "wall_seconds": m["wall_seconds"]}


def fastest(runs: list) -> dict:
    """Of repeated runs of the same steps (the same results, by the bit-identical restart), the one
    whose steps after the first took the least compute time (wall minus output): the VM's noise
    only ever adds time."""
    return min(runs, key=lambda m: later_steps(m)["seconds_per_step"])


def measure(args, case_dir: Path, run_base: Path, threads: int, n: int, warm_dir: Path) -> dict:
    """Restarts from warm_dir's checkpoint for 1 + n steps, args.repeat times; the fastest one's
    steps 2 .. n+1."""
    runs = []
    for _ in range(max(1, getattr(args, "repeat", 1))):
        m = solve(args, case_dir, run_base, threads, 1 + n, warm_dir)
        if m["exit_code"] != 0:
            return m
        if "step_wall_seconds" not in m:
            raise RuntimeError(f"{run_base}: run.h5 has no per-step timers (an older bfsph-solve?)")
        runs.append(m)
    d = later_steps(fastest(runs))
    d["repeats"] = len(runs)
    return d


def size_result(args, case: str, dx: float, w: int, n: int, nthreads: int) -> dict:
    base = args.out_dir / f"{case}-{fmt_dx(dx)}"
    log(f"{case} dx = {fmt_dx(dx)}: preprocess")
    t0 = time.monotonic()
    counts = preprocess(args, case, dx, base / "case")
    log(f"  {counts['fluid']} fluid / {counts['total']} particles; warm-up {w} steps")
    warm = solve(args, base / "case", base / "warmup", nthreads, w, None)
    if warm["exit_code"] != 0:
        raise RuntimeError(f"warm-up run of {case} dx={dx} failed: {warm.get('error')}")
    # The folder relative to the repository (performance.json names no machine's paths).
    rel = os.path.relpath(base.resolve(), ROOT)
    res = {"case": case, "dx": dx, "dir": str(base) if rel.startswith("..") else rel,
           "particles": counts, "warmup_steps": w,
           "measured_steps": n, "runs": {}}
    for t in sorted({1, nthreads}):
        log(f"  restarts of 1+{n} steps on {t} thread(s)")
        m = measure(args, base / "case", base / f"threads{t}", t, n, base / "warmup")
        if m["exit_code"] != 0:
            raise RuntimeError(f"{case} dx={dx} on {t} threads failed: {m.get('error')}")
        res["runs"][str(t)] = m
    # Output: the warm-up run wrote the t = 0 snapshot and one checkpoint; a restart one checkpoint.
    ckpt = res["runs"][str(nthreads)]["checkpoint_seconds"]
    res["checkpoint_seconds"] = ckpt
    res["snapshot_seconds"] = max(0.0, warm["phases"].get("output", 0.0) - ckpt)
    res["warmup"] = warm
    res["bench_seconds"] = time.monotonic() - t0
    res["measured_utc"] = utc_now()
    res["git_commit"] = git_info()["commit"]
    derive(res, nthreads)
    return res


def case_settings(case: str) -> dict:
    with open(ROOT / "geometries" / case / "case.toml", "rb") as f:
        c = tomllib.load(f)
    t = c.get("time", {})
    return {"output_interval": float(t.get("output_interval", 0.1)),
            "checkpoint_interval": float(t.get("checkpoint_interval", 60.0)),
            "end": float(t.get("end", 1.0)), "cfl": float(t.get("cfl", 0.2)),
            "g": float(c.get("physics", {}).get("g", 9.81))}


def max_fluid_depth(case_h5: Path) -> float:
    import h5py
    import numpy as np
    with h5py.File(case_h5, "r") as f:
        kind = f["particles/kind"][()]
        zeta = f["particles/zeta"][()]
    return float(np.max(zeta[kind == 0]))


def derive(res: dict, nthreads: int) -> None:
    """Adds the derived figures (throughput, shares, efficiency, memory, projections)."""
    n_all = res["particles"]["total"]
    n_fluid = res["particles"]["fluid"]
    settings = case_settings(res["case"])
    for t, m in res["runs"].items():
        s = m["seconds_per_step"]
        m["particle_steps_per_second"] = n_all / s
        m["fluid_particle_steps_per_second"] = n_fluid / s
        m["seconds_per_particle_step"] = s / n_all
        m["phase_share"] = {k: v / s for k, v in m["phases_per_step"].items() if k != "output"}
        m["ppe_share"] = (m["phases_per_step"]["ppe_assembly"] + m["phases_per_step"]["ppe_solve"]) / s
        m["bytes_per_particle"] = m["max_rss_bytes"] / n_all
        m["bytes_per_fluid_particle"] = m["max_rss_bytes"] / n_fluid
        # Output amortised over a real run: one snapshot per output interval of simulated time,
        # one checkpoint per checkpoint interval of wall time.
        m["output_seconds_per_step"] = (res["snapshot_seconds"] * m["dt_mean"] /
                                        settings["output_interval"] +
                                        res["checkpoint_seconds"] * s / settings["checkpoint_interval"])
        m["seconds_per_simulated_second"] = (s + m["output_seconds_per_step"]) / m["dt_mean"]
    one, par = res["runs"].get("1"), res["runs"].get(str(nthreads))
    if one is not None and par is not None and nthreads > 1:
        res["omp_efficiency"] = {}
        for k in COMPUTE_PHASES + ["total"]:
            t1 = one["seconds_per_step"] if k == "total" else one["phases_per_step"][k]
            tp = par["seconds_per_step"] if k == "total" else par["phases_per_step"][k]
            res["omp_efficiency"][k] = t1 / (nthreads * tp) if tp > 0 else None
    # Projected wall time of the whole case (time.end) on all cores: steps per simulated second
    # from the measured window's mean dt (early in a dam break: the acceleration limit, an
    # optimistic step count) and from the CFL limit at the ideal dam-break front speed
    # 2 sqrt(g H0), H0 the deepest water at t = 0 (the steps once the front runs).
    depth = max_fluid_depth(ROOT / res["dir"] / "case" / "case.h5")
    par = par or one
    res["case_end_time"] = settings["end"]
    res["projection"] = {
        "window_dt_mean": par["dt_mean"],
        "window_steps_per_simulated_second": 1 / par["dt_mean"],
        "window_wall_seconds": settings["end"] * par["seconds_per_simulated_second"],
    }
    if depth > 0:
        u = 2 * math.sqrt(settings["g"] * depth)
        dt_cfl = settings["cfl"] * res["dx"] / u
        spp = par["seconds_per_step"] + par["output_seconds_per_step"] * dt_cfl / par["dt_mean"]
        res["projection"].update({
            "front_speed": u, "cfl_dt": dt_cfl, "cfl_steps_per_simulated_second": 1 / dt_cfl,
            "cfl_wall_seconds": settings["end"] / dt_cfl * spp,
        })


def solver_sets(spec: str) -> list:
    """--set values of a solver spec "name[+key=value...]" (see SOLVER_VARIANTS)."""
    name, *extras = spec.split("+")
    return [f'ppe.solver="{name}"'] + [f"ppe.{e}" for e in extras]


def solver_steps(spec: str, n: int, amg_reuse_default: int = 1) -> int:
    """Measured steps for a solver spec: with amg_reuse_steps = K (given, or the default for
    bicgstab_amg) a multiple of K, so that the window (steps 2 .. n+1 after a restart, which builds
    at step 1) holds its share of rebuilds."""
    name, *extras = spec.split("+")
    k = amg_reuse_default if name == "bicgstab_amg" else 1
    for extra in extras:
        key, _, value = extra.partition("=")
        if key == "amg_reuse_steps":
            k = int(value)
    return k * math.ceil(n / k)


def solver_result(args, size: dict, solver: str, tol: float, nthreads: int,
                  amg_reuse: int) -> dict:
    case, dx = size["case"], size["dx"]
    n = solver_steps(solver, size["measured_steps"], amg_reuse)
    base = args.out_dir / f"{case}-{fmt_dx(dx)}"
    tag = f"{solver}-tol{tol:g}"
    sets = solver_sets(solver) + [f"ppe.tolerance={tol:g}"]
    log(f"  solver {solver}, tolerance {tol:g}: restarts of 1+{n} steps on {nthreads} thread(s)")
    preprocess(args, case, dx, base / f"case-{tag}", sets)
    m = measure(args, base / f"case-{tag}", base / f"solver-{tag}", nthreads, n, base / "warmup")
    row = {"case": case, "dx": dx, "fluid": size["particles"]["fluid"],
           "total": size["particles"]["total"], "solver": solver, "tolerance": tol,
           "threads": nthreads, "steps": n, "exit_code": m["exit_code"],
           "repeats": m.get("repeats", 1)}
    if m["exit_code"] != 0:
        row["error"] = m.get("error", "")
        return row
    row.update({"ppe_solve_seconds_per_step": m["phases_per_step"]["ppe_solve"],
                "ppe_assembly_seconds_per_step": m["phases_per_step"]["ppe_assembly"],
                "seconds_per_step": m["seconds_per_step"],
                "ppe_iterations_mean": m["ppe_iterations_mean"],
                "ppe_iterations_max": m["ppe_iterations_max"],
                "ppe_residual_max": m["ppe_residual_max"], "max_rss_bytes": m["max_rss_bytes"]})
    return row


def profile(args, size: dict, nthreads: int) -> dict:
    case, dx, n = size["case"], size["dx"], size["measured_steps"]
    base = args.out_dir / f"{case}-{fmt_dx(dx)}"
    data = base / "perf.data"
    # Skip most of the start-up and first step: recording starts after half the time the
    # measurement's 1-thread restart took to the end of its first step (all of it can exceed the
    # whole of this run when the machine's load changes, leaving no samples).
    delay = int(500 * size["runs"]["1"]["first_steps_process_seconds"])
    log(f"perf record: {case} dx = {fmt_dx(dx)}, 1+{n} steps on 1 thread, the first {delay} ms skipped")
    m = solve(args, base / "case", base / "perf", 1, 1 + n, base / "warmup", perf_data=data,
              perf_delay_ms=delay)
    if m["exit_code"] != 0:
        return {"error": m.get("error", "perf record failed")}
    r = run(["perf", "report", "--stdio", "--no-children", "-g", "none", "-i", data,
             "--percent-limit", "0.3"], check=False)
    (base / "perf-report.txt").write_text(r.stdout)
    rows = parse_perf_report(r.stdout, args.profile_top)
    if not rows:
        return {"error": f"perf recorded no samples after the {delay} ms delay; see "
                         f"{rel(base / 'perf-report.txt')}"}
    rc = run(["perf", "report", "--stdio", "--children", "--sort", "symbol", "-g", "none", "-i", data,
              "--percent-limit", "1"], check=False)
    (base / "perf-report-children.txt").write_text(rc.stdout)
    inclusive = parse_perf_children(rc.stdout, args.profile_top + 5)
    return {"case": case, "dx": dx, "fluid": size["particles"]["fluid"], "steps": n,
            "delay_ms": delay, "threads": 1,
            "command": f"perf record -F 200 --call-graph dwarf -D {delay} bfsph-solve --restart "
            f"--max-steps {1 + n}; perf report --no-children / --children --sort symbol",
            "top": rows, "inclusive": inclusive,
            "report_file": rel(base / "perf-report.txt")}


# ---- machine ---------------------------------------------------------------------------------

def machine_info() -> dict:
    info = {"hostname": platform.node(), "kernel": platform.release(), "cores": os.cpu_count()}
    try:
        lscpu = run(["lscpu"]).stdout
        m = re.search(r"Model name:\s*(.*)", lscpu)
        info["cpu_model"] = m.group(1).strip() if m else "?"
    except Exception:  # noqa: BLE001
        info["cpu_model"] = "?"
    try:
        mem = Path("/proc/meminfo").read_text()
        info["memory_bytes"] = int(re.search(r"MemTotal:\s*(\d+) kB", mem).group(1)) * 1024
    except Exception:  # noqa: BLE001
        pass
    info["load_average_start"] = list(os.getloadavg())
    return info


def git_info() -> dict:
    try:
        commit = run(["git", "rev-parse", "HEAD"]).stdout.strip()
        dirty = bool(run(["git", "status", "--porcelain", "--untracked-files=no"]).stdout.strip())
        branch = run(["git", "rev-parse", "--abbrev-ref", "HEAD"]).stdout.strip()
        return {"commit": commit, "dirty": dirty, "branch": branch}
    except Exception:  # noqa: BLE001
        return {"commit": "?", "dirty": None, "branch": "?"}


# ---- targets and report ------------------------------------------------------------------------

def nearest(sizes: list, n: float) -> dict:
    return min(sizes, key=lambda s: abs(math.log(s["particles"]["fluid"] / n)))


def targets(report: dict) -> list:
    sizes = report["sizes"]
    p = str(report["threads_all"])
    rows = []
    # 1. Per-particle cost 1e4 -> 1e6, one thread (the least noisy), same case where possible.
    small, large = nearest(sizes, 1e4), nearest(sizes, 1e6)
    same = [s for s in sizes if s["case"] == large["case"]]
    if len(same) >= 2:
        small = nearest(same, 1e4)
    if small is not large:
        c0 = small["runs"]["1"]["seconds_per_particle_step"]
        c1 = large["runs"]["1"]["seconds_per_particle_step"]
        change = c1 / c0 - 1
        rows.append({"target": "per-particle cost change 10^4 -> 10^6 < 30 %",
                     "measured": f"{100 * change:+.0f} % ({small['case']} {small['particles']['fluid']} "
                                 f"-> {large['case']} {large['particles']['fluid']} fluid; "
                                 f"{c0 * 1e6:.3g} -> {c1 * 1e6:.3g} us/particle-step, 1 thread)",
                     "value": change, "met": abs(change) < 0.30})
    # 2. PPE share at 1e5.
    s5 = nearest(sizes, 1e5)
    share = s5["runs"][p]["ppe_share"]
    rows.append({"target": "PPE share (assembly + solve) <= 50 % at 10^5",
                 "measured": f"{100 * share:.0f} % ({s5['case']} dx = {fmt_dx(s5['dx'])}, "
                             f"{s5['particles']['fluid']} fluid, {p} threads)",
                 "value": share, "met": share <= 0.50})
    # 3. OpenMP efficiency, operators and assembly, every size with >= 5e4 fluid particles.
    big = [s for s in sizes if s["particles"]["fluid"] >= 5e4 and "omp_efficiency" in s]
    for phase in ("operators", "ppe_assembly"):
        # A phase too short to time (a mean of 0) has no efficiency.
        timed = [s for s in big if s["omp_efficiency"].get(phase) is not None]
        if not timed:
            continue
        worst = min(timed, key=lambda s: s["omp_efficiency"][phase])
        e = worst["omp_efficiency"][phase]
        rows.append({"target": f"OpenMP efficiency of {phase} >= 80 %",
                     "measured": f"{100 * e:.0f} % (lowest over sizes >= 5e4 fluid: {worst['case']} "
                                 f"dx = {fmt_dx(worst['dx'])}; T1 / ({p} T{p}))",
                     "value": e, "met": e >= 0.80})
    # 4. Memory at 1e6.
    mem = max(large["runs"][t]["max_rss_bytes"] for t in large["runs"])
    per = mem / large["particles"]["total"]
    per_fluid = mem / large["particles"]["fluid"]
    # Marginal cost between the two largest sizes of that case (without the fixed process RSS).
    marginal = ""
    if len(same) >= 2:
        a, b = sorted(same, key=lambda s: s["particles"]["total"])[-2:]
        ma = max(a["runs"][t]["max_rss_bytes"] for t in a["runs"])
        dn = b["particles"]["total"] - a["particles"]["total"]
        if dn > 0:
            marginal = f"; marginal {(mem - ma) / dn:.0f} B per particle from dx = {fmt_dx(a['dx'])}"
    rows.append({"target": "peak memory < 1 KiB/particle at 10^6",
                 "measured": f"{per:.0f} B per particle ({per_fluid:.0f} B per fluid particle; "
                             f"peak RSS {mem / 2**30:.2f} GiB, {large['case']} "
                             f"{large['particles']['fluid']} fluid{marginal})",
                 "value": per_fluid, "met": per_fluid < 1024})
    rows += solver_targets(report)
    # 5. Projected 40 s CADAM run at dx = 0.02.
    cad = [s for s in sizes if s["case"] == "cadam_bump" and abs(s["dx"] - 0.02) < 1e-12]
    if cad:
        pr = cad[0]["projection"]
        worst = max(pr["window_wall_seconds"], pr.get("cfl_wall_seconds", 0))
        rows.append({"target": f"projected wall time of the {cad[0]['case_end_time']:g} s CADAM run "
                               "at dx = 0.02 < 10 min",
                     "measured": f"{pr.get('cfl_wall_seconds', float('nan')) / 60:.0f} min with the "
                                 f"CFL step at the front speed {pr.get('front_speed', float('nan')):.2f} m/s "
                                 f"(dt {pr.get('cfl_dt', float('nan')):.2e} s); "
                                 f"{pr['window_wall_seconds'] / 60:.0f} min with the measured "
                                 f"window's dt {pr['window_dt_mean']:.2e} s; {p} threads",
                     "value": worst, "met": worst < 600})
    return rows


def solver_targets(report: dict) -> list:
    """The step-cost targets again for each solver of the comparison other than the default,
    from its rows (all cores, tolerance 1e-8, ppe.tolerance's default): per-particle cost from the smallest to the
    largest size it was measured at, its PPE share nearest 10^5, and the CADAM dx = 0.02
    projection scaled by its seconds per step."""
    rows = []
    comparison = [r for r in report.get("solver_comparison", [])
                  if "seconds_per_step" in r and r["tolerance"] == 1e-8]
    by_size = {(s["case"], round(s["dx"], 12)): s for s in report["sizes"]}
    p = str(report["threads_all"])
    for solver in dict.fromkeys(r["solver"] for r in comparison):
        if solver == report.get("default_solver", "bicgstab_amg"):
            continue
        mine = sorted((r for r in comparison if r["solver"] == solver), key=lambda r: r["total"])
        if len(mine) >= 2 and mine[-1]["total"] > 5 * mine[0]["total"]:
            a, b = mine[0], mine[-1]
            c0, c1 = a["seconds_per_step"] / a["total"], b["seconds_per_step"] / b["total"]
            change = c1 / c0 - 1
            rows.append({"target": f"per-particle cost change < 30 %, `{solver}`",
                         "measured": f"{100 * change:+.0f} % ({a['case']} {a['fluid']} -> "
                                     f"{b['case']} {b['fluid']} fluid; {c0 * 1e6:.3g} -> "
                                     f"{c1 * 1e6:.3g} us/particle-step, {p} threads)",
                         "value": change, "met": abs(change) < 0.30})
        if "ppe_assembly_seconds_per_step" in mine[0]:
            r5 = min(mine, key=lambda r: abs(math.log(r["fluid"] / 1e5)))
            share = (r5["ppe_assembly_seconds_per_step"] + r5["ppe_solve_seconds_per_step"]) / \
                r5["seconds_per_step"]
            rows.append({"target": f"PPE share <= 50 % at 10^5, `{solver}`",
                         "measured": f"{100 * share:.0f} % ({r5['case']} dx = {fmt_dx(r5['dx'])}, "
                                     f"{r5['fluid']} fluid, {p} threads)",
                         "value": share, "met": share <= 0.50})
        cad = [r for r in mine if r["case"] == "cadam_bump" and abs(r["dx"] - 0.02) < 1e-12]
        size = by_size.get(("cadam_bump", 0.02))
        if cad and size and "cfl_wall_seconds" in size.get("projection", {}):
            ratio = cad[0]["seconds_per_step"] / size["runs"][p]["seconds_per_step"]
            wall = size["projection"]["cfl_wall_seconds"] * ratio
            rows.append({"target": f"projected CADAM dx = 0.02 run < 10 min, `{solver}`",
                         "measured": f"{wall / 60:.0f} min (the default's CFL projection times "
                                     f"{ratio:.2f}, its seconds per step against the default's)",
                         "value": wall, "met": wall < 600})
    return rows


def g3(x) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "–"
    return f"{x:.3g}"


def table_symbol(row: dict) -> str:
    """A profiled symbol for a markdown table cell: pipes escaped, at most 140 characters."""
    sym = row["symbol"].replace("|", "\\|")
    return sym[:137] + "..." if len(sym) > 140 else sym


def memory_table(report: dict) -> list:
    """Peak memory by the phase that raised it, bytes per particle (all particles), 1 thread."""
    rows = [(s, s["runs"]["1"]) for s in report["sizes"]
            if "peak_raise_bytes" in s["runs"].get("1", {})]
    if not rows:
        return []
    L = ["## Peak memory by phase (bytes per particle, 1 thread)\n",
         "The 1+N-step restart's peak resident set, split by what raised it (`run.h5` "
         "/timing/peak_rss_start_bytes and /timing/peak_raise_bytes: the solver reads the peak "
         "(getrusage) at the start and end of every timed phase). *Before the first step* holds "
         "the program, the libraries, the case and checkpoint data and the particle arrays; a "
         "phase's share is how far it raised the peak (neighbour lists, operator weights, the "
         "PPE matrix, the solver's hierarchy): memory it reuses from buffers freed earlier, such "
         "as the checkpoint's read buffers, is not charged to it.\n"]
    L.append("| case | dx | all particles | before the first step | " + " | ".join(PHASES) +
             " | peak | peak [MiB] |")
    L.append("|---|---|---|---|" + "---|" * len(PHASES) + "---|---|")
    for s, m in rows:
        n = s["particles"]["total"]
        raises = m["peak_raise_bytes"]
        peak = m["peak_rss_start_bytes"] + sum(raises.values())
        L.append(f"| {s['case']} | {fmt_dx(s['dx'])} | {n} | {m['peak_rss_start_bytes'] / n:.0f} | "
                 + " | ".join(f"{raises.get(k, 0) / n:.0f}" for k in PHASES)
                 + f" | {peak / n:.0f} | {peak / 2**20:.0f} |")
    L.append("")
    return L


def real_runs(runs_dir: Path, case: str = "cadam_bump", dx: float = 0.02, end: float = 40.0) -> list:
    """The completed validation runs of case at dx under runs_dir (`make case` / `make cases`
    folders), each made in one process (so that its run.h5 timing covers the whole run): steps,
    wall time, threads, phase totals, mean PPE iterations, and the settings that change the step
    count (time.cfl, physics.friction) from the resolved case. Only runs whose resolved case has
    this dx and reaches `end` count; a folder that cannot be read is left out."""
    import h5py
    import numpy as np
    out = []
    for d in sorted(runs_dir.glob(f"{case}-{fmt_dx(dx)}*")):
        f_run = d / "run.h5"
        if not f_run.is_file():
            continue
        try:
            with h5py.File(f_run, "r") as f:
                status = h5_text(f.attrs.get("status", b""))
                steps, part = int(f.attrs.get("steps", 0)), int(f.attrs.get("process_steps", -1))
                if status != "completed" or steps != part:
                    continue
                names = h5_text(f["timing/names"][()])
                c = tomllib.loads(h5_text(f["case"][()]))
                run_dx = float(c.get("particles", {}).get("dx", float("nan")))
                if not (abs(run_dx - dx) <= 1e-9 * dx and float(f.attrs["end_time"]) >= end - 1e-9):
                    continue
                it = np.asarray(f["log/ppe_iterations"][()], dtype=float)
                out.append({
                    "folder": d.name, "started": h5_text(f.attrs.get("started", b"?")),
                    "steps": steps, "end_time": float(f.attrs["end_time"]),
                    "wall_seconds": float(f.attrs["wall_seconds"]),
                    "threads": int(f.attrs.get("process_threads", f.attrs.get("threads", 0))),
                    "phases": phase_seconds(names, f["timing/seconds"][()]),
                    "ppe_iterations_mean": float(it.mean()) if it.size else float("nan"),
                    "cfl": float(c.get("time", {}).get("cfl", float("nan"))),
                    "friction": str(c.get("physics", {}).get("friction", "?")),
                })
        except (OSError, KeyError, ValueError, TypeError, tomllib.TOMLDecodeError):
            continue
    return out


def bounds(report: dict) -> list:
    """For each target not met, the measured profile that bounds it (issue #6: "or, for any that
    is not, the measured profile that explains what bounds it")."""
    L = []
    unmet = [t["target"] for t in report.get("targets", []) if not t["met"]]
    sizes = report["sizes"]
    p = str(report["threads_all"])
    if any(t.startswith("peak memory") for t in unmet):
        split = [s for s in sizes if "peak_raise_bytes" in s["runs"].get("1", {})]
        if split:
            s = max(split, key=lambda s: s["particles"]["total"])
            m, n = s["runs"]["1"], s["particles"]["total"]
            r = m["peak_raise_bytes"]
            pairs = r.get("neighbours", 0) + r.get("operators", 0)
            ppe = r.get("ppe_assembly", 0) + r.get("ppe_solve", 0)
            L.append(f"- **Peak memory** ({s['case']} dx = {fmt_dx(s['dx'])}, {n} particles, 1 thread; "
                     "the split above): before the first step "
                     f"{m['peak_rss_start_bytes'] / n:.0f} B per particle (program, libraries, case, "
                     f"checkpoint read buffers, particle fields); the neighbour list and the operators' "
                     f"per-pair weights {pairs / n:.0f} B; the PPE — its matrix and the multigrid "
                     f"hierarchy built from it — {ppe / n:.0f} B, {100 * ppe / n / 1024:.0f} % of the "
                     "1 KiB target by itself."
                     + (" With operator weights stored per pair (a full support of radius 3 dx holds "
                        "about 28 neighbours) and an assembled PPE the target cannot be met: it needs "
                        "weights recomputed where they are used and a matrix-free pressure solve."
                        if ppe + m["peak_rss_start_bytes"] >= 1024 * n else ""))
    cad_runs = report.get("real_runs", [])
    if any("CADAM" in t for t in unmet) and cad_runs:
        cad = [s for s in sizes if s["case"] == "cadam_bump" and abs(s["dx"] - 0.02) < 1e-12]
        speedup = None
        if cad and "1" in cad[0]["runs"] and p in cad[0]["runs"]:
            speedup = cad[0]["runs"]["1"]["seconds_per_step"] / cad[0]["runs"][p]["seconds_per_step"]
        L.append("- **The 40 s CADAM run at dx = 0.02**, measured whole (`make case` / `make cases` "
                 "folders in `runs/`, each run in one process; its run.h5 /timing):\n")
        L.append("| run | started | time.cfl | friction | threads | steps | wall [min] | s/step | PPE it/step | "
                 + " | ".join(COMPUTE_PHASES + ["output"]) + " | s/step needed for 10 min | factor "
                 f"| factor on {p} threads |")
        L.append("|---|---|---|---|---|---|---|---|---|" + "---|" * (len(COMPUTE_PHASES) + 1) + "---|---|---|")
        def on_all(r, factor):
            if r["threads"] == int(p):
                return f"{factor:.1f}"
            return f"*{factor / speedup:.1f}*" if speedup and r["threads"] == 1 else "–"

        for r in cad_runs:
            sps = r["wall_seconds"] / r["steps"]
            need = 600 / r["steps"]
            named = sum(v for k, v in r["phases"].items() if k != "other")
            ph = dict(r["phases"], other=max(0.0, r["wall_seconds"] - named))
            L.append(f"| `{r['folder']}` | {r['started'][:16]} | {r['cfl']:g} | {r['friction']} | {r['threads']} | "
                     f"{r['steps']} | {r['wall_seconds'] / 60:.0f} | {sps:.3g} | "
                     f"{r['ppe_iterations_mean']:.1f} | "
                     + " | ".join(f"{100 * ph.get(k, 0) / r['wall_seconds']:.0f} %"
                                  for k in COMPUTE_PHASES + ["output"])
                     + f" | {need:.3g} | {sps / need:.1f} | {on_all(r, sps / need)} |")
        extra = ""
        if speedup:
            extra = (f" A 1-thread run's factor on {p} threads (*projected*) divides by this size's "
                     f"speed-up in the scaling table, {speedup:.2f} (1 against {p} threads).")
        effs = [s["omp_efficiency"]["ppe_solve"] for s in sizes
                if (s.get("omp_efficiency") or {}).get("ppe_solve") is not None]
        mine = [r for r in cad_runs if r["threads"] == int(p)]
        if effs and mine:
            r = max(mine, key=lambda r: r["phases"].get("ppe_solve", 0) / r["wall_seconds"])
            share = r["phases"].get("ppe_solve", 0) / r["wall_seconds"]
            largest = max(r["phases"], key=lambda k: r["phases"][k])
            extra += (f" On {p} threads the PPE solve takes {100 * share:.0f} % of `{r['folder']}`"
                      + (" (its largest phase)" if largest == "ppe_solve" else "")
                      + f"; its OpenMP efficiency is {100 * min(effs):.0f}–{100 * max(effs):.0f} % "
                      "in the table above: the multigrid V-cycle runs in hypre, whose Debian build "
                      "has no OpenMP, and only the Krylov loop's products around it are parallel.")
        compare = ""
        if cad:
            parts = []
            for r in cad_runs:
                m = cad[0]["runs"].get(str(r["threads"]))
                if m:
                    parts.append(f"`{r['folder']}` {r['wall_seconds'] / r['steps'] / m['seconds_per_step']:.2f}× "
                                 f"the bench's s/step on {r['threads']} thread(s), "
                                 f"{r['ppe_iterations_mean']:.1f} PPE iterations a step against "
                                 f"{m['ppe_iterations_mean']:.1f}")
            if parts:
                compare = (" A whole run's step against the bench's (its first steps): "
                           + "; ".join(parts) + ". Besides the bore's PPE iterations, in a mixed "
                           "flow a particle's neighbours sit far apart in memory, so the gathers "
                           "are slower than on the initial lattice (docs/decisions.md).")
        L.append("\n  The step count is set by the CFL limit at the bore's speed (`time.cfl`), the "
                 "step's cost by the phases above." + compare + " A run's run.h5 names the commit "
                 "of its binary (bfsph_commit; runs made before that attribute do not)."
                 + extra + "\n")
    return L


def markdown(report: dict) -> str:
    mi, gi, p = report["machine"], report["git"], str(report["threads_all"])
    L = []
    L.append("# bfsph solver performance\n")
    L.append(f"Written by `{report['command']}` ({report['started_utc']} – {report['finished_utc']} "
             f"UTC, {report['bench_seconds'] / 60:.1f} min); every number below comes from that run "
             f"(`{report.get('json', 'reports/performance.json')}` holds all of them).\n")
    L.append(f"- **machine**: {mi.get('cpu_model')}, {mi['cores']} cores, "
             f"{mi.get('memory_bytes', 0) / 2**30:.1f} GiB RAM, Linux {mi['kernel']}; load average "
             f"{mi['load_average_start'][0]:.2f} at the start, {mi['load_average_end'][0]:.2f} at the end"
             + (" (**busy machine: timings are noisy**)" if max(mi['load_average_start'][0],
                                                                mi['load_average_end'][0]) > 0.5 * mi['cores'] + 0.5
                else ""))
    L.append(f"- **code**: git {gi['commit'][:12]} on `{gi['branch']}`"
             + (" with uncommitted changes" if gi.get("dirty") else ""))
    reused = [s for s in report["sizes"] if s.get("reused")]
    reused_rows = [r for r in report["solver_comparison"] if r.get("reused")]
    if reused or reused_rows:
        when = sorted({f"{x.get('measured_utc')} UTC, git {str(x.get('git_commit'))[:12]}"
                       for x in reused + reused_rows})
        L.append(f"- **reused** (`--reuse`): {len(reused)} of {len(report['sizes'])} sizes and "
                 f"{len(reused_rows)} of {len(report['solver_comparison'])} solver runs were measured "
                 f"by an earlier invocation ({'; '.join(when)}) and read back from its "
                 "`result.json` files and report JSON; the rest by this one")
    L.append(f"- **threads**: 1 and {p} (`bfsph-solve --threads`, OMP_NUM_THREADS set to match)")
    L.append("- **method**: per size, `bfsph-preprocess` with "
             + ", ".join(f"`{s}`" for s in COMMON_SETS)
             + " (no output inside a run); a warm-up run of W steps; then, per thread count (1, all cores), "
             "a `bfsph-solve --restart --max-steps 1+N` from its checkpoint "
             f"under `/usr/bin/time -v`, run {report.get('repeat', 1)} time(s), "
             "the fastest counting (noise on a shared VM only adds time). A process records each of its "
             "steps' wall time and phase times (`run.h5` /timing/step_wall_seconds, "
             "/timing/step_seconds); every figure per step is the mean over its steps 2 .. N+1, which "
             "leaves out the warm-up, the start-up and the first step of a process (it allocates and "
             "first touches every buffer, and costs up to twice a later step by an amount that varies "
             "from run to run), and all thread counts and solvers time the same steps. Seconds per "
             "step = mean(step wall − output); "
             "`other` = wall time outside the named phases (Δt choice, guards, logging). Particle counts "
             "include wall and dummy particles unless labelled fluid.\n")

    L.append("## Scaling\n")
    L.append("| case | dx [m] | fluid | all particles | W+1+N steps | threads | s/step | particle-steps/s "
             "| µs/particle-step | PPE it/step | mean dt [s] | s per simulated s | peak RSS [MiB] "
             "| B/particle | B/fluid particle |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in report["sizes"]:
        for t, m in s["runs"].items():
            L.append(f"| {s['case']} | {fmt_dx(s['dx'])} | {s['particles']['fluid']} | "
                     f"{s['particles']['total']} | {s['warmup_steps']}+1+{s['measured_steps']} | {t} | "
                     f"{g3(m['seconds_per_step'])} | {g3(m['particle_steps_per_second'])} | "
                     f"{g3(m['seconds_per_particle_step'] * 1e6)} | {m['ppe_iterations_mean']:.1f} | "
                     f"{g3(m['dt_mean'])} | {g3(m['seconds_per_simulated_second'])} | "
                     f"{m['max_rss_bytes'] / 2**20:.0f} | {m['bytes_per_particle']:.0f} | "
                     f"{m['bytes_per_fluid_particle']:.0f} |")
    L.append("\n`s per simulated s` = (s/step + amortised output) / mean Δt of the measured steps; "
             "early in a dam break Δt is set by the acceleration limit, larger than once the front "
             "runs (see the projection in the targets).\n")

    L += memory_table(report)
    L.append("## Time per phase (seconds per step, share of the step)\n")
    hdr = ["neighbours", "operators", "ppe_assembly", "ppe_solve", "shifting", "other"]
    L.append("| case | dx | fluid | threads | " + " | ".join(hdr) + " | output (amortised) |")
    L.append("|---|---|---|---|" + "---|" * len(hdr) + "---|")
    for s in report["sizes"]:
        for t, m in s["runs"].items():
            cells = [f"{g3(m['phases_per_step'][k])} ({100 * m['phase_share'][k]:.0f} %)" for k in hdr]
            L.append(f"| {s['case']} | {fmt_dx(s['dx'])} | {s['particles']['fluid']} | {t} | "
                     + " | ".join(cells) + f" | {g3(m['output_seconds_per_step'])} |")
    L.append("\nOutput is not part of the measured steps: one snapshot (measured "
             "in the warm-up run) per `time.output_interval` of simulated time plus one checkpoint "
             "per `time.checkpoint_interval` of wall time, at the case's own settings, per step.\n")
    L.append("| case | dx | snapshot write [s] | checkpoint write [s] |")
    L.append("|---|---|---|---|")
    for s in report["sizes"]:
        L.append(f"| {s['case']} | {fmt_dx(s['dx'])} | {g3(s['snapshot_seconds'])} | "
                 f"{g3(s['checkpoint_seconds'])} |")

    L.append(f"\n## OpenMP efficiency T1 / ({p} T{p})\n")
    L.append("| case | dx | fluid | " + " | ".join(COMPUTE_PHASES) + " | whole step |")
    L.append("|---|---|---|" + "---|" * len(COMPUTE_PHASES) + "---|")
    for s in report["sizes"]:
        if "omp_efficiency" not in s:
            continue
        e = s["omp_efficiency"]
        L.append(f"| {s['case']} | {fmt_dx(s['dx'])} | {s['particles']['fluid']} | "
                 + " | ".join(f"{100 * e[k]:.0f} %" if e[k] is not None else "–" for k in COMPUTE_PHASES)
                 + f" | {100 * e['total']:.0f} % |")

    L.append("\n## Targets (issue #6)\n")
    L.append("| target | measured | |")
    L.append("|---|---|---|")
    for r in report["targets"]:
        L.append(f"| {r['target']} | {r['measured']} | {'met' if r['met'] else '**not met**'} |")
    L.append("\nThe CADAM projection takes the larger of two step counts: the mean Δt of the measured "
             "(early, acceleration-limited) steps, and the CFL limit `time.cfl · dx / (2 √(g H0))` at the "
             "ideal dam-break front speed, H0 the deepest water at t = 0; seconds per step are the "
             f"measured ones on {p} threads, output amortised as above.\n")
    why = bounds(report)
    if why:
        L.append("### What bounds the targets not met\n")
        L += why
        L.append("")

    L.append("## PPE solvers\n")
    L.append("The same N steps (steps 2 .. N+1 of a restart from the same warm-up checkpoint), "
             f"{p} threads, `--set ppe.solver=... --set ppe.tolerance=...`. Solvers: "
             + ", ".join(f"`{s}`" for s in report["solvers"]) + ". A `+key=value` solver is that "
             "solver with `ppe.key = value`; with `amg_reuse_steps = K` N is rounded up to a "
             "multiple of K, so that the measured steps hold their share of hierarchy builds "
             "(the restart's first step builds one; every K-th step after it builds the next).\n")
    L.append("| case | dx | fluid | solver | tolerance | ppe_solve s/step | PPE it/step (max) "
             "| max residual | s/step | peak RSS [MiB] |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in report["solver_comparison"]:
        if r["exit_code"] != 0:
            L.append(f"| {r['case']} | {fmt_dx(r['dx'])} | {r['fluid']} | `{r['solver']}` | "
                     f"{r['tolerance']:g} | failed: {r.get('error', '')[:160].replace('|', '/')} | | | | |")
            continue
        L.append(f"| {r['case']} | {fmt_dx(r['dx'])} | {r['fluid']} | `{r['solver']}` | "
                 f"{r['tolerance']:g} | {g3(r['ppe_solve_seconds_per_step'])} | "
                 f"{r['ppe_iterations_mean']:.1f} ({r['ppe_iterations_max']}) | "
                 f"{r['ppe_residual_max']:.1e} | {g3(r['seconds_per_step'])} | "
                 f"{r['max_rss_bytes'] / 2**20:.0f} |")
    if report.get("profile"):
        pr = report["profile"]
        L.append("\n## Profile\n")
        if "error" in pr:
            L.append(f"perf failed: {pr['error']}")
        else:
            L.append(f"`{pr['command']}`: {pr['case']} dx = {fmt_dx(pr['dx'])} ({pr['fluid']} fluid), "
                     f"1+{pr['steps']} restarted steps, 1 thread; recording starts {pr['delay_ms']} ms in, "
                     "half the measurement's time to the end of its first step, so most of the start-up is left "
                     "out but part of the first step may be in (approximate), and the closing "
                     "checkpoint is in; share of samples in self time. "
                     f"Full report: `{pr['report_file']}` (not committed).\n")
            L.append("| self % | library | symbol |")
            L.append("|---|---|---|")
            for row in pr["top"]:
                L.append(f"| {row['percent']:.1f} | {row['dso']} | `{table_symbol(row)}` |")
            if pr.get("inclusive"):
                L.append("\nInclusive share (the function and everything it calls; the solver's and "
                         "Eigen's functions and the page-fault handler), from the same samples:\n")
                L.append("| inclusive % | self % | function |")
                L.append("|---|---|---|")
                for row in pr["inclusive"]:
                    L.append(f"| {row['children']:.1f} | {row['self']:.1f} | `{table_symbol(row)}` |")
    return "\n".join(L) + "\n"


def parse_sizes(text: str) -> list:
    out = []
    for item in text.split(","):
        parts = item.strip().split(":")
        if len(parts) != 4:
            raise argparse.ArgumentTypeError(f"size '{item}' is not case:dx:W:N")
        out.append((parts[0], float(parts[1]), int(parts[2]), int(parts[3])))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", type=Path, default=ROOT / "build" / "bin")
    ap.add_argument("--out-dir", type=Path, default=None,
                    help="run folders (default runs/bench, with --quick runs/bench-quick)")
    ap.add_argument("--report", type=Path, default=None,
                    help="writes REPORT.md and REPORT.json (default reports/performance; with "
                         "--quick runs/bench-quick/performance, so the committed report stays)")
    ap.add_argument("--sizes", type=parse_sizes, help="case:dx:W:N,... (default: SIZES)")
    ap.add_argument("--quick", action="store_true", help="three small sizes, one solver size")
    ap.add_argument("--solvers", help="comma-separated ppe.solver names (default: all that the preprocessor accepts)")
    ap.add_argument("--solver-sizes", help="case:dx,... (default: SOLVER_SIZES)")
    ap.add_argument("--tolerances", help="comma-separated ppe.tolerance values (default: 1e-8,1e-6)")
    ap.add_argument("--threads", type=int, default=os.cpu_count(), help="the 'all cores' count")
    ap.add_argument("--repeat", type=int, default=2,
                    help="runs of each restart (1+N steps); the fastest counts (default 2)")
    ap.add_argument("--profile", nargs="?", const="auto", default=None,
                    help="perf profile at case:dx (default: the size nearest 1e5 fluid particles)")
    ap.add_argument("--profile-top", type=int, default=15)
    ap.add_argument("--reuse", action="store_true",
                    help="take a size's measurements from OUT_DIR/<case>-<dx>/result.json when it "
                         "exists (same W, N, threads) instead of rerunning it")
    args = ap.parse_args(argv)
    if args.out_dir is None:
        args.out_dir = ROOT / "runs" / ("bench-quick" if args.quick else "bench")
    if args.report is None:
        args.report = (ROOT / "runs" / "bench-quick" / "performance" if args.quick
                       else ROOT / "reports" / "performance")
    args.bin = args.bin.resolve()
    args.out_dir = args.out_dir.resolve()
    sizes = args.sizes or (QUICK_SIZES if args.quick else SIZES)
    # The solver choices and the default, from one listing of the parameters.
    default_solver, choices, amg_reuse = "bicgstab_amg", KNOWN_SOLVERS, 1
    try:
        listing = run([args.bin / "bfsph-preprocess", "--list-parameters"]).stdout
        default_solver = parse_solver_choices(listing, default=True)
        choices = parse_solver_choices(listing)
        amg_reuse = parse_integer_default(listing, "ppe", "amg_reuse_steps")
    except (RuntimeError, ValueError) as e:
        log(f"could not read the solver list ({e}); using {KNOWN_SOLVERS}, default {default_solver}")
    if args.solvers:
        solvers = args.solvers.split(",")
    elif SOLVERS is not None:
        solvers = list(SOLVERS)
    else:
        solvers = list(choices) + [v for v in SOLVER_VARIANTS if v.split("+")[0] in choices]
    tolerances = [float(t) for t in args.tolerances.split(",")] if args.tolerances else TOLERANCES
    if args.solver_sizes is not None:
        solver_sizes = [(c, float(d)) for c, d in (x.split(":") for x in args.solver_sizes.split(",") if x)]
    else:
        solver_sizes = QUICK_SOLVER_SIZES if args.quick else SOLVER_SIZES + SOLVER_SIZES_SOME
    if not Path("/usr/bin/time").exists():
        print("bench: /usr/bin/time is missing (Debian package `time`; run scripts/install-deps.sh)",
              file=sys.stderr)
        return 1
    started = time.monotonic()
    script_args = [a for a in (argv if argv is not None else sys.argv[1:])]
    if os.environ.get("BFSPH_BENCH_FROM_MAKE"):
        shown = [a for k, a in enumerate(script_args)
                 if a != "--bin" and not (k > 0 and script_args[k - 1] == "--bin")]
        command = "make bench" + (f" BENCH_ARGS='{' '.join(shown)}'" if shown else "")
    else:
        command = "scripts/bench.py " + " ".join(script_args)
    report = {"command": command.strip(), "json": rel(args.report.with_suffix(".json")),
              "started_utc": utc_now(),
              "machine": machine_info(), "git": git_info(), "threads_all": args.threads,
              "repeat": args.repeat,
              "solvers": solvers, "default_solver": default_solver, "tolerances": tolerances, "sizes": [], "solver_comparison": []}
    args.out_dir.mkdir(parents=True, exist_ok=True)
    previous = {}
    if args.reuse and args.report.with_suffix(".json").exists():
        previous = json.loads(args.report.with_suffix(".json").read_text())
    stamp = {"measured_utc": previous.get("started_utc", "?"),
             "git_commit": previous.get("git", {}).get("commit", "?")}
    for case, dx, w, n in sizes:
        saved = args.out_dir / f"{case}-{fmt_dx(dx)}" / "result.json"
        if args.reuse and saved.exists():
            r = json.loads(saved.read_text())
            if (r["warmup_steps"], r["measured_steps"], r["threads_all"], method_of(r),
                    saved_repeats(r)) == (w, n, args.threads, METHOD, max(1, args.repeat)):
                log(f"{case} dx = {fmt_dx(dx)}: reusing {rel(saved)}")
                for k, v in stamp.items():
                    r.setdefault(k, v)
                r["reused"] = True
                report["sizes"].append(r)
                continue
        r = size_result(args, case, dx, w, n, args.threads)
        r["threads_all"] = args.threads
        r["method"] = METHOD
        saved.write_text(json.dumps(r, indent=1) + "\n")
        report["sizes"].append(r)
    by_key = {(s["case"], round(s["dx"], 12)): s for s in report["sizes"]}
    for case, dx, *some in solver_sizes:
        s = by_key.get((case, round(dx, 12)))
        size_solvers = [v for v in some[0] if v in solvers] if some else solvers
        size_tolerances = some[1] if some else tolerances
        if s is None:
            log(f"solver comparison: {case} dx = {dx:g} is not among the sizes; skipped")
            continue
        log(f"solver comparison at {case} dx = {fmt_dx(dx)}")
        for solver in size_solvers:
            for tol in size_tolerances:
                old = [r for r in previous.get("solver_comparison", [])
                       if r.get("method") == METHOD and (r["case"], round(r["dx"], 12), r["solver"], r["tolerance"], r["threads"],
                           r["steps"], saved_repeats(r)) == (case, round(dx, 12), solver, tol, args.threads,
                                           solver_steps(solver, s["measured_steps"], amg_reuse),
                                           max(1, args.repeat))]
                saved = args.out_dir / f"{case}-{fmt_dx(dx)}" / f"solver-{solver}-tol{tol:g}.json"
                if args.reuse and saved.exists():
                    row = json.loads(saved.read_text())
                    if row.get("method") != METHOD or (row["threads"], row["steps"], saved_repeats(row)) != (
                            args.threads, solver_steps(solver, s["measured_steps"], amg_reuse),
                            max(1, args.repeat)):
                        row = None
                    elif "reused" not in row:
                        log(f"  solver {solver}, tolerance {tol:g}: reusing {rel(saved)}")
                        row["reused"] = True
                else:
                    row = None
                if row is None and old:
                    log(f"  solver {solver}, tolerance {tol:g}: reusing the previous report's row")
                    row = dict(old[0], reused=True)
                    for k, v in stamp.items():
                        row.setdefault(k, v)
                if row is None:
                    row = solver_result(args, s, solver, tol, args.threads, amg_reuse)
                    row.update(measured_utc=utc_now(), git_commit=report["git"]["commit"],
                               method=METHOD)
                    saved.write_text(json.dumps(row, indent=1) + "\n")
                report["solver_comparison"].append(row)
    if args.profile:
        if args.profile == "auto":
            target = nearest(report["sizes"], 1e5)
        else:
            c, d = args.profile.split(":")
            target = by_key[(c, round(float(d), 12))]
        report["profile"] = profile(args, target, args.threads)
    report["real_runs"] = real_runs(ROOT / "runs")
    report["targets"] = targets(report)
    report["machine"]["load_average_end"] = list(os.getloadavg())
    report["finished_utc"] = utc_now()
    report["bench_seconds"] = time.monotonic() - started
    args.report.parent.mkdir(parents=True, exist_ok=True)
    args.report.with_suffix(".json").write_text(json.dumps(report, indent=1) + "\n")
    args.report.with_suffix(".md").write_text(markdown(report))
    print(markdown(report))
    log(f"wrote {args.report.with_suffix('.md')} and .json in {report['bench_seconds'] / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
