#!/usr/bin/python3
"""Validation report: every run folder under RUNS/ -> OUT/validation.md and OUT/plots/<case>.png.

Usage: report.py [--runs runs] [--geometries geometries] [--out reports]   (what `make report` runs)

One table row per run folder (case, dx, end time): fluid particles, steps, wall time,
particle-steps per second, PPE share, status and the case's error metric(s):
  - gauge RMSE per gauge with a gauge_depth reference (summary.json "gauges"): of the vol depth
    (rmse_m) and of the top depth (rmse_top_m), labelled "(vol)" and "(top)"; a summary.json
    written before the two definitions (no rmse_top_m) has one RMSE, of the earlier depth (the
    top of the contiguous particle column), labelled without either,
  - front RMSE Z per front_position reference (summary.json "fronts", dam_break_flat),
  - for still-water cases (STILL_WATER_CASES) the metrics of scripts/still_water_metrics.py,
    recomputed from the run's snapshots, H = the case's [[fluid]] level,
  - every number in a "cavity" object of summary.json (the planned lid_driven_cavity case);
    keys containing "error" or "rmse" are plotted.
Each case README's block between "<!-- make report: begin -->" and "<!-- make report: end -->"
is rewritten with that case's rows (a README without the markers, or a case without a run
folder, is left alone), so the READMEs' current tables are the batch's; the same block of the
top README.md (--readme) gets one row per run of the batch (`make cases`: each case's
validation.runs) with its error metrics, wall time and threads. Run folders are named, not
linked: runs/ is not part of the repository.
Whatever is absent is skipped and said so. A folder without summary.json, or with a status other
than "completed", is still a row; a case of GEOMETRIES/ with no run folder is listed as not run.
Per case, a log-log plot of each error metric against wall time, one point per run (labelled by
dx), rendered by gnuplot (pngcairo, else png) with its .dat and .gp next to the PNG.
The output depends only on RUNS/, GEOMETRIES/, the machine and the git commit (no timestamp), and
is written under temporary names and renamed: regenerating with the same inputs gives the same
markdown.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

STILL_WATER_CASES = {"still_water_bump"}
FOLDER_RE = re.compile(r"^(?P<case>.+?)-(?P<dx>[0-9.eE+-]+?)(?:-t(?P<tend>[0-9.eE+-]+))?$")


# ---- reading one run folder ----------------------------------------------------------------------

def read_json(path):
    try:
        with open(path) as f:
            return json.load(f), None
    except FileNotFoundError:
        return None, "no summary.json"
    except (OSError, ValueError) as e:
        return None, f"unreadable summary.json ({e.__class__.__name__})"


def read_toml(path):
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return None


def run_parts(path):
    """The solve processes of a run, in order, from run.h5 /monitors/processes:
    [{threads, steps, wall}]; [] for a run.h5 without them (or none)."""
    if not os.path.exists(path):
        return []
    try:
        import h5py
        with h5py.File(path, "r") as f:
            if "monitors/processes/steps" not in f:
                return []
            g = f["monitors/processes"]
            parts = [{"start": int(k), "threads": int(t), "steps": int(n), "wall": float(w)}
                     for k, t, n, w in zip(g["start_step"][()], g["threads"][()], g["steps"][()],
                                           g["wall_seconds"][()])]
    except Exception:  # a run still being written or a corrupt file: report, do not fail
        return []
    # A process killed before its end (SIGKILL, a machine that went down) left no record: the next
    # one starts past where the last record ended. Its wall time is not known.
    reached = 0
    for p in parts:
        if p["start"] > reached:
            p["wall"] = None
        reached = p["start"] + p["steps"]
    return parts


def run_h5_attrs(path):
    """Root attributes of run.h5 (status, dx, end_time, threads, ...) or {} if absent/unreadable."""
    if not os.path.exists(path):
        return {}
    try:
        import h5py
        with h5py.File(path, "r") as f:
            return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    except Exception:  # a run still being written or a corrupt file: report, do not fail
        return {"status": "unreadable run.h5"}


def to_float(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def read_run(folder):
    """Everything the report needs from one run folder; missing pieces stay None."""
    name = os.path.basename(folder.rstrip("/"))
    summary, summary_problem = read_json(os.path.join(folder, "summary.json"))
    resolved = read_toml(os.path.join(folder, "case.resolved.toml"))
    attrs = run_h5_attrs(os.path.join(folder, "run.h5"))
    m = FOLDER_RE.match(name)
    run = dict(folder=folder, name=name, summary=summary, resolved=resolved, metrics=[],
               notes=[])
    # case, dx, end time: the resolved case is authoritative, then run.h5, then the folder name
    run["case"] = ((resolved or {}).get("case", {}).get("name") or (summary or {}).get("case")
                   or (m.group("case") if m else name))
    run["dx"] = ((resolved or {}).get("particles", {}).get("dx") or to_float(attrs.get("dx"))
                 or (to_float(m.group("dx")) if m else None))
    run["t_end"] = ((resolved or {}).get("time", {}).get("end") or to_float(attrs.get("end_time"))
                    or (to_float(m.group("tend")) if m and m.group("tend") else None))
    run["threads"] = attrs.get("threads")
    if summary is None:
        what = summary_problem + (" (not postprocessed)" if summary_problem.startswith("no ")
                                  else "")
        if attrs.get("status"):
            what += f"; run.h5: {attrs['status']}"
        elif not os.path.exists(os.path.join(folder, "run.h5")):
            what += "; no run.h5 (not solved)"
        run["status"] = what
    else:
        run["status"] = summary.get("status") or "unknown"
    s = summary or {}
    for key in ("fluid_particles", "steps", "wall_seconds", "particle_steps_per_second",
                "ppe_solve_share", "last_time_s"):
        run[key] = s.get(key)
    # run.h5's root attributes time only the last process of a restarted run: the whole run's
    # time is the sum of its processes' records.
    parts = run_parts(os.path.join(folder, "run.h5"))
    if len(parts) > 1 or any(p["wall"] is None for p in parts):
        threads = sorted({p["threads"] for p in parts if p["threads"] is not None})
        run["threads"] = "/".join(map(str, threads)) if threads else None
        if all(p["wall"] is not None for p in parts) and run["fluid_particles"]:
            run["wall_seconds"] = sum(p["wall"] for p in parts)
            run["particle_steps_per_second"] = (run["fluid_particles"] *
                                                sum(p["steps"] for p in parts) /
                                                max(1e-9, run["wall_seconds"]))
            run["notes"].append(f"restarted from a checkpoint: wall time of the {len(parts)} "
                                "parts in run.h5 summed (steps redone after a restart count)")
        else:
            run["wall_seconds"] = run["particle_steps_per_second"] = None
            run["notes"].append("restarted from a checkpoint; a process left no record (killed): "
                                "wall time of the whole run not known")
    run["ok"] = run["status"] == "completed"
    if run["t_end"] and run["last_time_s"] is not None \
            and run["last_time_s"] < run["t_end"] * (1 - 1e-9):
        run["ok"] = False
        run["status"] += f" (only to t = {run['last_time_s']:g} s)"
    collect_metrics(run)
    return run


def add_metric(run, label, value, unit="", plot=True):
    run["metrics"].append(dict(label=label, value=value, unit=unit, plot=plot))


def collect_metrics(run):
    s = run["summary"] or {}
    for g in s.get("gauges") or []:
        name = g.get("name")
        if "rmse_m" not in g:
            run["notes"].append(f"gauge {name}: no reference (max depth "
                                f"{fmt(g.get('max_depth_m'))} m)")
            continue
        ref = g.get("reference_label") or "reference"
        if "rmse_top_m" in g:
            add_metric(run, f"gauge {name} RMSE (vol) vs {ref}", g.get("rmse_m"), "m")
            add_metric(run, f"gauge {name} RMSE (top) vs {ref}", g.get("rmse_top_m"), "m")
        else:  # written before the two definitions: rmse_m is of the column-top depth
            add_metric(run, f"gauge {name} RMSE vs {ref}", g.get("rmse_m"), "m")
    for f in s.get("fronts") or []:
        add_metric(run, f"front RMSE Z vs {f.get('reference_label')}", f.get("rmse_Z"))
    if run["case"] in STILL_WATER_CASES:
        still_water(run)
    cavity = s.get("cavity")
    if isinstance(cavity, dict):
        for key, value in flatten(cavity):
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                add_metric(run, f"cavity {key}", value,
                           plot=("error" in key.lower() or "rmse" in key.lower()))
    elif cavity is not None:
        run["notes"].append("cavity block is not an object: ignored")


def flatten(d, prefix=""):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from flatten(v, f"{prefix}{k}.")
        else:
            yield f"{prefix}{k}", v


def still_water(run):
    fluids = (run["resolved"] or {}).get("fluid") or []
    levels = [f.get("level") for f in fluids if f.get("type") == "level"]
    if len(levels) != 1 or len(fluids) != 1:
        run["notes"].append("still-water metrics: need exactly one [[fluid]] level in "
                            "case.resolved.toml")
        return
    try:
        import still_water_metrics
        m = still_water_metrics.metrics(run["folder"], float(levels[0]))
    except Exception as e:  # no snapshots, no case.h5, no h5py: say so and go on
        run["notes"].append(f"still-water metrics unavailable: {e}")
        return
    add_metric(run, "still water max |u|/sqrt(gH)", m["speed"])
    add_metric(run, "still water max |p - rho g (H - y)|/(rho g H)", m["pressure"])
    add_metric(run, "still water surface spread / dx", m["surface_dx"])
    add_metric(run, "still water min zeta", m["zeta"], "m", plot=False)
    run["notes"].append("still-water targets " + ("met" if m["ok"] else "MISSED")
                        + f" (H = {float(levels[0]):g} m, {m['snapshots']} snapshots)")


# ---- formatting -----------------------------------------------------------------------------------

def fmt(v, digits=3):
    if v is None:
        return "—"
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    if isinstance(v, (int, str)) and not isinstance(v, bool):
        return str(v)
    return f"{v:.{digits}g}"


def fmt_int(v):
    return "—" if v is None else f"{int(v):,}".replace(",", " ")


def md_escape(text):
    return str(text).replace("|", "\\|")


def machine():
    info = {}
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            key, _, value = line.partition(":")
            info[key.strip()] = value.strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    model = info.get("Model name", "unknown CPU (lscpu unavailable)")
    cpus = info.get("CPU(s)", str(os.cpu_count() or "?"))
    try:
        cores = int(info["Core(s) per socket"]) * int(info.get("Socket(s)", "1"))
        cores = f"{cores} cores, {cpus} CPUs"
    except (KeyError, ValueError):
        cores = f"{cpus} CPUs"
    return f"{model}, {cores}"


def git_commit(repo):
    try:
        head = subprocess.run(["git", "-C", repo, "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", repo, "status", "--porcelain",
                                "--untracked-files=no"], capture_output=True, text=True,
                               check=True).stdout.strip()
        return head + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


# ---- plots ----------------------------------------------------------------------------------------

def series_of(case_runs):
    """{series label: [(wall_seconds, value, dx), ...]} of the plottable metrics of one case."""
    end_times = {r["t_end"] for r in case_runs}
    series = {}
    for r in case_runs:
        for m in r["metrics"]:
            if not m["plot"]:
                continue
            label = m["label"] + (f" [{m['unit']}]" if m["unit"] else "")
            if len(end_times) > 1:
                label += f" (t_end = {fmt(r['t_end'])} s)"
            series.setdefault(label, [])
            v, w = m["value"], r["wall_seconds"]
            if isinstance(v, (int, float)) and v > 0 and isinstance(w, (int, float)) and w > 0:
                series[label].append((w, v, r["dx"]))
    return {k: sorted(v) for k, v in series.items() if v}


def gnuplot_quote(text):
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"') + '"'


def plot_case(case, series, plot_dir):
    """Writes <case>.dat/.gp and renders <case>.png; returns None or the reason it did not."""
    if not series:
        return "no error metric with a positive value and a wall time"
    gnuplot = shutil.which("gnuplot")
    dat, gp, png = (f"{case}.{ext}" for ext in ("dat", "gp", "png"))
    with open(os.path.join(plot_dir, dat), "w") as f:
        for k, (label, points) in enumerate(series.items()):
            f.write(f"# index {k}: {label}\n# wall_s error dx_m\n")
            for w, v, dx in points:
                f.write(f"{w:.10g} {v:.10g} {fmt(dx, 6)}\n")
            f.write("\n\n")
    plots = []
    widest = max(range(len(series)), key=lambda k: len(list(series.values())[k]))
    for k, label in enumerate(series):
        plots.append(f"{gnuplot_quote(dat)} index {k} using 1:2 with linespoints pt 7 lw 2 "
                     f"title {gnuplot_quote(label)}")
        if k == widest:  # the dx labels once, on the series with the most runs
            plots.append(f"{gnuplot_quote(dat)} index {k} using 1:2:(sprintf('dx %s', "
                         f"stringcolumn(3))) with labels offset 1,0.7 font ',8' notitle")
    script = "\n".join([
        f"# speed versus error of {case}: rerun with `gnuplot {gp}` in this folder",
        "set terminal TERMINAL noenhanced size 900,600",
        f"set output {gnuplot_quote(png)}",
        "set logscale xy",
        "set format y '%.0e'",
        "set xlabel 'wall time [s]'",
        "set ylabel 'error (units in validation.md)'",
        f"set title {gnuplot_quote(case + ': error against wall time, one point per dx')}",
        "set key below vertical",
        "set grid",
        "set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1",
        "plot " + ", \\\n     ".join(plots), ""])
    if gnuplot is None:
        with open(os.path.join(plot_dir, gp), "w") as f:
            f.write(script.replace("TERMINAL", "pngcairo"))
        return "gnuplot not installed (the .dat and .gp are written)"
    problem = None
    for terminal in ("pngcairo", "png"):
        with open(os.path.join(plot_dir, gp), "w") as f:
            f.write(script.replace("TERMINAL", terminal))
        r = subprocess.run([gnuplot, gp], cwd=plot_dir, capture_output=True, text=True)
        if r.returncode == 0 and os.path.getsize(os.path.join(plot_dir, png)) > 0:
            return None
        problem = (r.stderr.strip().splitlines() or ["no output"])[-1]
    return f"gnuplot failed: {problem}"


# ---- the report -----------------------------------------------------------------------------------

def sort_key(r):
    return (r["case"], r["t_end"] if r["t_end"] is not None else math.inf,
            -(r["dx"] or 0), r["name"])


RUN_COLUMNS = ("dx [m] | end time [s] | fluid particles | steps | wall [s] | threads | "
               "particle-steps/s | PPE share | status | error metric | folder")


def run_row(r, with_case=True):
    """One markdown table row of a run. The folder is named, not linked: runs/ is not part of the
    repository, so a link would break in every clone."""
    metrics = [f"{md_escape(m['label'])} = {fmt(m['value'])}{(' ' + m['unit']) if m['unit'] else ''}"
               for m in r["metrics"]] + [md_escape(n) for n in r["notes"]]
    status = r["status"] if r["ok"] else f"**{r['status']}**"
    share = r["ppe_solve_share"]
    cells = [md_escape(r["case"])] if with_case else []
    cells += [fmt(r["dx"], 6), fmt(r["t_end"], 6),
              fmt_int(r["fluid_particles"]), fmt_int(r["steps"]),
              fmt_wall(r["wall_seconds"]),
              fmt(r["threads"]), fmt_int(r["particle_steps_per_second"]),
              "—" if share is None else f"{100 * share:.0f} %", md_escape(status),
              "<br>".join(metrics) if metrics else "no error metric",
              f"`{md_escape(r['name'])}`"]
    return "| " + " | ".join(cells) + " |"


def fmt_wall(seconds):
    return "—" if seconds is None else f"{seconds:.1f}"


def summary_row(r, tag=None):
    """One row of the README's results table: a run of the batch (its case and TAG) with its
    error metrics (the plotted ones: the errors against a reference), their values, its wall time
    and threads."""
    errors = [m for m in r["metrics"] if m["plot"]]
    labels = [md_escape(m["label"]) for m in errors] or [md_escape(n) for n in r["notes"]] \
        or ["no error metric"]
    values = [fmt(m["value"]) + (f" {m['unit']}" if m["unit"] else "") for m in errors] or ["—"]
    if not r["ok"]:
        labels.insert(0, f"**{md_escape(r['status'])}**")
        values.insert(0, "")
    case = md_escape(r["case"]) + (f" ({md_escape(tag)})" if tag else "")
    cells = [case, fmt(r["dx"], 6), fmt(r["t_end"], 6), "<br>".join(labels),
             "<br>".join(values), fmt_wall(r["wall_seconds"]), fmt(r["threads"])]
    return "| " + " | ".join(cells) + " |"


README_COLUMNS = "case | dx [m] | end time [s] | error metric | value | wall [s] | threads"


README_BEGIN = "<!-- make report: begin -->"
README_END = "<!-- make report: end -->"


def update_case_readmes(geometries_dir, runs_dir, runs):
    """Rewrites the block between README_BEGIN and README_END of each case README with the table
    of that case's run folders, so the README's current numbers are the batch's. A README
    without the markers, or a case without a run folder (a clean checkout before `make cases`),
    is left as it is."""
    for case in sorted({r["case"] for r in runs}):
        path = os.path.join(geometries_dir, case, "README.md")
        try:
            text = open(path).read()
        except OSError:
            continue
        begin, end = text.find(README_BEGIN), text.find(README_END)
        if begin < 0 or end < begin:
            continue
        rows = [run_row(r, with_case=False) for r in runs if r["case"] == case]
        block = [README_BEGIN,
                 f"Written by `make report` from the run folders `{os.path.basename(runs_dir)}/"
                 f"{case}-*` (one row per folder; `make cases` makes the runs listed in "
                 "`validation.runs`); do not edit by hand.", "",
                 "| " + RUN_COLUMNS + " |", "|" + "---|" * (RUN_COLUMNS.count("|") + 1),
                 *rows, ""]
        new = text[:begin] + "\n".join(block) + text[end:]
        if new != text:
            with open(path + ".tmp", "w") as f:
                f.write(new)
            os.replace(path + ".tmp", path)


def case_dx_text(case_toml):
    """The case's dx as scripts/run_case.sh reads it (the first `dx = ...` line), for folder
    names."""
    try:
        with open(case_toml) as f:
            for line in f:
                m = re.match(r"dx *= *([0-9.eE+-]*)", line)
                if m:
                    return m.group(1)
    except OSError:
        pass
    return ""


def batch_folders(geometries_dir, cases):
    """The run folders `make cases` makes (scripts/run_cases.sh): per case, one per line of its
    validation.runs (DX TEND TAG ..., "-" for the case's own value or no tag), or the case at its
    own dx when it has no such file; named as scripts/run_case.sh names them. {folder: tag}."""
    folders = {}
    for case in cases:
        own_dx = case_dx_text(os.path.join(geometries_dir, case, "case.toml"))
        try:
            with open(os.path.join(geometries_dir, case, "validation.runs")) as f:
                lines = [l.split("#", 1)[0].split() for l in f]
        except OSError:
            lines = [["-", "-", "-"]]
        for fields in lines:
            if len(fields) < 3:
                continue
            dx, tend, tag = (None if v == "-" else v for v in fields[:3])
            folders[f"{case}-{dx or own_dx}" + (f"-t{tend}" if tend else "") +
                    (f"-{tag}" if tag else "")] = tag
    return folders


def update_readme(readme, report_md, runs, folders):
    """Rewrites the marked block of the top README with one row per run of the batch (`folders`)
    that has a run folder; left alone without the markers or without any such run."""
    try:
        text = open(readme).read()
    except OSError:
        return
    begin, end = text.find(README_BEGIN), text.find(README_END)
    batch = [r for r in runs if r["name"] in folders]
    if begin < 0 or end < begin or not batch:
        return
    link = os.path.relpath(report_md, os.path.dirname(readme))
    block = [README_BEGIN,
             "Written by `make report` from the runs of `make cases` (the ones each case's "
             f"`validation.runs` lists), wall times on {machine()}; every run folder, with its "
             f"particles, steps and PPE share, is in [`{link}`]({link}). Do not edit by hand.", "",
             "| " + README_COLUMNS + " |", "|" + "---|" * (README_COLUMNS.count("|") + 1),
             *[summary_row(r, folders[r["name"]]) for r in sorted(batch, key=sort_key)], ""]
    new = text[:begin] + "\n".join(block) + text[end:]
    if new != text:
        with open(readme + ".tmp", "w") as f:
            f.write(new)
        os.replace(readme + ".tmp", readme)


def write_report(runs_dir, geometries_dir, out_dir, repo, skip_cases=(), readme=None):
    all_cases = sorted(d for d in os.listdir(geometries_dir)
                       if os.path.isfile(os.path.join(geometries_dir, d, "case.toml"))) \
        if os.path.isdir(geometries_dir) else []
    cases = [c for c in all_cases if c not in skip_cases]

    # A run folder is named <case>-<dx>... (scripts/run_case.sh) or holds a stage's output;
    # anything else under runs/ (the benchmark's and the alpha sweep's work folders) is not one.
    def is_run_folder(d):
        path = os.path.join(runs_dir, d)
        return (not d.startswith(".") and os.path.isdir(path) and
                not any(d.startswith(c + "-") for c in skip_cases) and
                (any(d.startswith(c + "-") for c in cases) or
                 any(os.path.exists(os.path.join(path, f))
                     for f in ("summary.json", "run.h5", "case.h5"))))

    folders = sorted(os.path.join(runs_dir, d) for d in os.listdir(runs_dir)
                     if is_run_folder(d)) if os.path.isdir(runs_dir) else []
    runs = sorted((r for r in map(read_run, folders) if r["case"] not in skip_cases),
                  key=sort_key)
    run_cases = sorted({r["case"] for r in runs})

    os.makedirs(out_dir, exist_ok=True)
    plot_tmp = tempfile.mkdtemp(prefix=".plots.", dir=out_dir)
    plot_problem = {}
    for case in run_cases:
        plot_problem[case] = plot_case(case, series_of([r for r in runs if r["case"] == case]),
                                       plot_tmp)

    rel_runs = os.path.relpath(runs_dir, out_dir)
    L = ["# Validation report", "",
         f"Generated by `make report` (`scripts/report.py`) from the run folders in "
         f"`{rel_runs}/`; rerun it to regenerate this file and `plots/`.", "",
         f"- **Machine:** {machine()}",
         f"- **Git commit:** `{git_commit(repo)}` (of the tree that generated the report; the "
         f"runs do not record the commit that produced them)",
         f"- **Run folders:** {len(runs)} "
         f"({sum(r['ok'] for r in runs)} completed to their end time, "
         f"{sum(not r['ok'] for r in runs)} missing, failed or incomplete)", ""]
    L += ["## Runs", "",
          "| case | " + RUN_COLUMNS + " |", "|---|" + "---|" * (RUN_COLUMNS.count("|") + 1)]
    L += [run_row(r) for r in runs]
    if not runs:
        L.append("| (no run folders) | | | | | | | | | | | |")
    not_run = [c for c in cases if c not in run_cases]
    L += ["", "## Cases without a run", ""]
    L += [f"- `{c}`: no folder in `{rel_runs}/` (`make case NAME={c}`)" for c in not_run] \
        or ["(none: every case in `geometries/` has at least one run folder)"]
    L += ["", "## Speed versus error", "",
          "Per case, each error metric against wall time (log-log), one point per run labelled by "
          "its dx; the plot's data and gnuplot script are next to it in `plots/`.", ""]
    for case in run_cases:
        L.append(f"### {case}")
        L.append("")
        if plot_problem[case] is None:
            L.append(f"![{case}: error against wall time](plots/{case}.png)")
        else:
            L.append(f"No plot: {plot_problem[case]}.")
        L.append("")

    plot_dir = os.path.join(out_dir, "plots")
    if os.path.isdir(plot_dir):
        shutil.rmtree(plot_dir)
    os.rename(plot_tmp, plot_dir)
    os.chmod(plot_dir, 0o755)
    md = os.path.join(out_dir, "validation.md")
    with open(md + ".tmp", "w") as f:
        f.write("\n".join(L))
    os.replace(md + ".tmp", md)
    update_case_readmes(geometries_dir, runs_dir, runs)
    if readme:
        update_readme(readme, md, runs, batch_folders(geometries_dir, cases))
    return md, runs


def main(argv=None):
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", default=os.path.join(here, "runs"))
    p.add_argument("--geometries", default=os.path.join(here, "geometries"))
    p.add_argument("--out", default=os.path.join(here, "reports"))
    p.add_argument("--readme", default=None,
                   help="the README whose marked block gets the batch's table (default: the "
                   "README.md next to the geometries folder)")
    p.add_argument("--skip-cases", default="",
                   help="space-separated cases reported elsewhere (the hard cases, the benchmark)")
    a = p.parse_args(argv)
    geometries = os.path.abspath(a.geometries)
    readme = a.readme or os.path.join(os.path.dirname(geometries), "README.md")
    md, runs = write_report(os.path.abspath(a.runs), geometries, os.path.abspath(a.out), here,
                            set(a.skip_cases.split()), os.path.abspath(readme))
    print(f"report: {md} ({len(runs)} run folders, "
          f"{sum(not r['ok'] for r in runs)} missing, failed or incomplete)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
