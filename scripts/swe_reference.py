#!/usr/bin/python3
"""A depth-averaged reference for a case's gauges: the 1D shallow-water equations on the case's
bed, with its Manning friction, against the same measured gauge depths as the particle runs.

  swe_reference.py CASE.toml [--dx DX] [--n N[,N...]] [--bed FILE] [--end T] [--interval S]
                   [--out GAUGES.csv] [--windows SECONDS] [--run OUT]

With --windows the error is also given per time window. With --run a particle run's
OUT/gauges.csv is scored too, on the same measured points (those inside the time both cover): its
<name>_depth_m columns, the vol depth (bfsph-postprocess; older runs' column-top depth).

Shallow water is the model the measured dam-break flume cases are usually validated with (and
the one a flume's Manning n belongs to). What it reaches against the data is a yardstick for the
2D particle runs: a difference both models share comes from what neither has (the experiment's
aeration, turbulence, 3D flow), not from the particle discretisation.

Scheme: finite volumes, HLL fluxes with the hydrostatic reconstruction of Audusse et al. (2004,
SIAM J. Sci. Comput. 25, 2050), which keeps still water exactly still over any bed and the depth
non-negative; reflective walls at x_min and x_max; Manning friction −g n² |q| q / h^(7/3)
implicit in each step (it can stop a column, never reverse it). First order: use --dx to check
that a result has converged.

The case needs "level" fluid regions only (a water level over [x0, x1]: depth = level − bed
wherever positive). The bed is the case's `geometry.bottom` polyline, or with --bed a
preprocessor's OUT/bottom.csv (its smoothed h, the bed the particle run had). Manning's n is the
case's physics.manning_n when physics.friction = "manning", else 0; --n overrides it."""
import argparse
import csv
import math
import os
import sys
import tomllib

import numpy as np

WET = 1e-6  # depth [m] below which a cell counts as dry (its velocity is zero)


def read_columns(path, names):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#")) if r]
    if len(rows) < 2:
        raise ValueError(f"{path}: needs a header line and at least one row")
    header = [h.strip() for h in rows[0]]
    for n in names:
        if n not in header:
            raise ValueError(f"{path}: no column {n!r} (columns: {', '.join(header)})")
    cols = [header.index(n) for n in names]
    try:
        data = np.array([[float(r[c]) for c in cols] for r in rows[1:]])
    except (ValueError, IndexError) as e:
        raise ValueError(f"{path}: {e}") from None
    return [data[:, k] for k in range(len(names))]


def key(table, name, where):
    """table[name], or an error naming the file and the key."""
    if name not in table:
        raise ValueError(f"{where}: missing key {name!r}")
    return table[name]


def number(table, name, where, default=None):
    """table[name] as a float (default if absent and given), or an error naming the key."""
    value = table.get(name, default) if default is not None else key(table, name, where)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where}: {name} = {value!r} is not a number")
    return float(value)


class Case:
    """What the shallow-water model takes from a case.toml."""

    def __init__(self, path, bed_file=None, manning_n=None):
        with open(path, "rb") as f:
            c = tomllib.load(f)
        folder = os.path.dirname(os.path.abspath(path))
        geometry = key(c, "geometry", path)
        self.x_min = number(geometry, "x_min", f"{path} [geometry]")
        self.x_max = number(geometry, "x_max", f"{path} [geometry]")
        if not self.x_max > self.x_min:
            raise ValueError(f"{path} [geometry]: x_max must be above x_min")
        if bed_file:
            bed = bed_file
            self.bed_x, self.bed_z = read_columns(bed_file, ["x", "h"])
        else:
            bed = os.path.join(folder, key(geometry, "bottom", f"{path} [geometry]"))
            self.bed_x, self.bed_z = read_columns(bed, ["x", "z"])
        if not (np.diff(self.bed_x) > 0).all():
            raise ValueError(f"{bed}: x must increase from row to row")
        physics = c.get("physics", {})
        self.g = number(physics, "g", f"{path} [physics]", 9.81)
        friction = physics.get("friction", "none")
        if manning_n is not None:
            self.n = manning_n
        elif friction == "manning":
            self.n = number(physics, "manning_n", f"{path} [physics]")
        elif friction == "none":
            self.n = 0.0
        else:
            raise ValueError(f"{path}: physics.friction = {friction!r}: give --n")
        self.levels = []
        for k, fl in enumerate(c.get("fluid", [])):
            where = f"{path} [[fluid]] {k + 1}"
            if fl.get("type") != "level":
                raise ValueError(f"{path}: fluid {k + 1} is {fl.get('type')!r}; the shallow-water "
                                 "reference needs \"level\" regions")
            self.levels.append(tuple(number(fl, n, where) for n in ("level", "x0", "x1")))
        self.end = number(c.get("time", {}), "end", f"{path} [time]", 0.0)
        self.gauges = {}
        for k, g in enumerate(c.get("gauge", [])):
            where = f"{path} [[gauge]] {k + 1}"
            x = number(g, "x", where)
            if not self.x_min <= x <= self.x_max:
                raise ValueError(f"{where}: x = {x} is outside [x_min, x_max]")
            self.gauges[key(g, "name", where)] = x
        self.references = {}
        for k, r in enumerate(c.get("reference", [])):
            if r.get("quantity") != "gauge_depth":
                continue
            where = f"{path} [[reference]] {k + 1}"
            name = key(r, "gauge", where)
            if name not in self.gauges:
                raise ValueError(f"{where}: gauge {name!r} is not a [[gauge]]")
            self.references[name] = read_columns(os.path.join(folder, key(r, "file", where)),
                                                 ["t_s", "depth_m"])


def initial_state(case, x):
    b = np.interp(x, case.bed_x, case.bed_z)
    h = np.zeros_like(x)
    for level, x0, x1 in case.levels:
        inside = (x >= x0) & (x <= x1)
        h[inside] = np.maximum(h[inside], level - b[inside])
    return b, np.maximum(h, 0), np.zeros_like(x)


def hll(g, hl, ul, hr, ur):
    cl, cr = np.sqrt(g * hl), np.sqrt(g * hr)
    sl, sr = np.minimum(ul - cl, ur - cr), np.maximum(ul + cl, ur + cr)
    fl = (hl * ul, hl * ul * ul + 0.5 * g * hl * hl)
    fr = (hr * ur, hr * ur * ur + 0.5 * g * hr * hr)
    ul_, ur_ = (hl, hl * ul), (hr, hr * ur)
    span = np.where(sr - sl > 1e-14, sr - sl, 1e-14)
    f = [np.where(sl >= 0, a, np.where(sr <= 0, c, (sr * a - sl * c + sl * sr * (r - l)) / span))
         for a, c, l, r in zip(fl, fr, ul_, ur_)]
    return f[0], f[1], np.maximum(np.abs(sl), np.abs(sr)).max()


def step(g, n, dx, b, h, q, cfl=0.45, dt_max=np.inf):
    """One forward-Euler step; returns (h, q, dt)."""
    u = np.where(h > WET, q / np.maximum(h, WET), 0.0)
    # Ghost cells mirror the walls.
    H = np.concatenate(([h[0]], h, [h[-1]]))
    U = np.concatenate(([-u[0]], u, [-u[-1]]))
    B = np.concatenate(([b[0]], b, [b[-1]]))
    b_face = np.maximum(B[:-1], B[1:])
    hl = np.maximum(0.0, H[:-1] + B[:-1] - b_face)  # hydrostatic reconstruction
    hr = np.maximum(0.0, H[1:] + B[1:] - b_face)
    f_h, f_q, speed = hll(g, hl, U[:-1], hr, U[1:])
    dt = min(cfl * dx / max(speed, 1e-12), dt_max)
    # The bed's share of the momentum flux at each face, seen from the cell on either side.
    right_of_left = f_q + 0.5 * g * (H[:-1] ** 2 - hl ** 2)
    left_of_right = f_q + 0.5 * g * (H[1:] ** 2 - hr ** 2)
    h_new = np.maximum(h - dt / dx * (f_h[1:] - f_h[:-1]), 0.0)
    q_new = q - dt / dx * (right_of_left[1:] - left_of_right[:-1])
    if n > 0:
        h_safe = np.maximum(h_new, WET)
        q_new = q_new / (1 + dt * g * n * n * np.abs(q_new) / h_safe ** (7.0 / 3.0))
    q_new = np.where(h_new > WET, q_new, 0.0)
    return h_new, q_new, dt


def solve(case, dx, end, interval=0.05, n=None):
    """Depth at each gauge every `interval` s: (t, {name: depths}), and the final state; with
    Manning's n, or the case's when n is None."""
    n = case.n if n is None else n
    cells = int(round((case.x_max - case.x_min) / dx))
    dx = (case.x_max - case.x_min) / cells
    x = case.x_min + (np.arange(cells) + 0.5) * dx
    b, h, q = initial_state(case, x)
    at = {name: min(cells - 1, int((xg - case.x_min) / dx)) for name, xg in case.gauges.items()}
    times, depths = [0.0], {name: [h[i]] for name, i in at.items()}
    t, k = 0.0, 1
    while t < end - 1e-12:
        target = min(k * interval, end)
        h, q, dt = step(case.g, n, dx, b, h, q, dt_max=target - t)
        t += dt
        if t >= target - 1e-12:
            t = target
            times.append(t)
            for name, i in at.items():
                depths[name].append(h[i])
            k += 1
    return np.array(times), {k: np.array(v) for k, v in depths.items()}, (x, b, h, q)


def measured_points(case, name, span):
    """The measured (t, depth) of a gauge inside the time span (t0, t1)."""
    rt, rd = case.references[name]
    inside = (rt >= span[0]) & (rt <= span[1])
    return rt[inside], rd[inside]


def window_errors(case, t, depths, width, span):
    """Per referenced gauge: {window start: (points, RMSE)} over windows of `width` seconds,
    on the measured points inside `span`."""
    out = {}
    for name in case.references:
        rt, rd = measured_points(case, name, span)
        diff = np.interp(rt, t, depths[name]) - rd
        rows = {}
        for k in range(int(math.ceil(span[1] / width))):
            w = (rt >= k * width) & (rt < (k + 1) * width)
            if w.any():
                rows[k * width] = (int(w.sum()), float(np.sqrt(np.mean(diff[w] ** 2))))
        out[name] = rows
    return out


def read_run_gauges(folder, names):
    path = os.path.join(folder, "gauges.csv")
    cols = read_columns(path, ["t_s"] + [f"{n}_depth_m" for n in names])
    if not (np.diff(cols[0]) > 0).all():
        raise ValueError(f"{path}: t_s must increase from row to row")
    return cols[0], dict(zip(names, cols[1:]))


# A bore at a gauge: the first sample at or above this depth (as scripts/peer_cadam/gauges.py).
BORE_DEPTH = 0.25


def first_time_at(t, depth, level):
    """'T s' of the first sample with depth >= level, or 'never'."""
    hit = np.nonzero(np.asarray(depth) >= level)[0]
    return f"{t[hit[0]]:.2f} s" if hit.size else "never"


def gauge_errors(case, t, depths, span):
    """Per referenced gauge: (points, RMSE, mean difference, arrival) over the measured points
    inside `span`; arrival = first depth above 0.02 m (as summary.json)."""
    out = {}
    for name in case.references:
        rt, rd = measured_points(case, name, span)
        diff = np.interp(rt, t, depths[name]) - rd
        wet = np.nonzero(depths[name] > 0.02)[0]
        arrival = t[wet[0]] if wet.size else math.nan
        rmse = float(np.sqrt(np.mean(diff ** 2))) if diff.size else math.nan
        out[name] = (int(diff.size), rmse, float(diff.mean()) if diff.size else math.nan, arrival)
    return out


def write_gauges(path, t, depths):
    tmp = f"{path}.tmp{os.getpid()}"
    try:
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["t_s"] + [f"{n}_depth_m" for n in depths])
            for k in range(t.size):
                w.writerow([f"{t[k]:.4f}"] + [f"{depths[n][k]:.6f}" for n in depths])
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case")
    p.add_argument("--dx", type=float, default=0.01, help="cell size [m] (default 0.01)")
    p.add_argument("--n", default=None,
                   help="Manning's n, or several separated by commas (default: the case's)")
    p.add_argument("--bed", default=None, help="a preprocessor's OUT/bottom.csv")
    p.add_argument("--end", type=float, default=None, help="end time [s] (default: the case's)")
    p.add_argument("--interval", type=float, default=0.05,
                   help="gauge sampling interval [s] (default 0.05)")
    p.add_argument("--out", default=None, help="write the gauge depths to this CSV")
    p.add_argument("--windows", type=float, default=None, help="RMSE per window of this many s")
    p.add_argument("--run", default=None,
                   help="a particle run's folder, scored on the same points")
    a = p.parse_args(argv[1:])
    try:
        try:
            ns = [float(v) for v in a.n.split(",")] if a.n else [None]
        except ValueError:
            raise ValueError(f"--n {a.n}: not a comma-separated list of numbers") from None
        if any(n is not None and not 0 <= n <= 0.2 for n in ns):
            raise ValueError(f"--n {a.n}: each n must be in [0, 0.2]")
        case = Case(a.case, a.bed, ns[0])
        end = a.end if a.end is not None else case.end
        if not 0 < end < math.inf:
            raise ValueError("the end time must be positive and finite (time.end or --end)")
        if not 0 < a.dx <= (case.x_max - case.x_min) / 4:
            raise ValueError(f"--dx {a.dx}: must be positive and at most a quarter of the domain")
        if not 0 < a.interval <= end:
            raise ValueError(f"--interval {a.interval}: must be in (0, end]")
        if a.windows is not None and not end / 10000 <= a.windows:
            raise ValueError(f"--windows {a.windows}: must be at least end / 10000")
        if a.out and len(ns) > 1:
            raise ValueError("--out takes one n")
        if a.out and (os.path.isdir(a.out)
                      or not os.path.isdir(os.path.dirname(os.path.abspath(a.out)))):
            raise ValueError(f"--out {a.out}: a folder, or in no such folder")
        run = read_run_gauges(a.run, list(case.references)) if a.run else None
    except (OSError, ValueError, tomllib.TOMLDecodeError) as e:
        print(f"swe_reference.py: {e}", file=sys.stderr)
        return 2
    # With a run, both are scored on the measured points inside the time both cover.
    span = (max(0.0, run[0][0]), min(end, run[0][-1])) if run else (0.0, end)
    if span[1] - span[0] < end:
        print(f"scored over {span[0]:g}–{span[1]:g} s, the time the run covers")
    if run:
        for name, (points, rmse, bias, _) in gauge_errors(case, *run, span).items():
            print(f"{name} of {a.run}: RMSE {rmse:.4f} m over {points} points, mean difference "
                  f"{bias:+.4f} m")
    theirs = window_errors(case, *run, a.windows, span) if run and a.windows else {}
    for n in ns:
        n = case.n if n is None else n
        t, depths, _ = solve(case, a.dx, end, a.interval, n)
        if a.out:
            write_gauges(a.out, t, depths)
        print(f"shallow water, dx = {a.dx} m, Manning n = {n}, to {end} s")
        for name, (points, rmse, bias, arrival) in gauge_errors(case, t, depths, span).items():
            print(f"  {name}: RMSE {rmse:.4f} m over {points} points, mean difference "
                  f"{bias:+.4f} m, arrival {arrival:.2f} s, bore >= {BORE_DEPTH} m at "
                  f"{first_time_at(t, depths[name], BORE_DEPTH)}")
        if a.windows:
            for name, rows in window_errors(case, t, depths, a.windows, span).items():
                print(f"  {name} by window: start [s], points, RMSE shallow water [m]"
                      + (", RMSE run [m]" if run else ""))
                for start, (points, rmse) in rows.items():
                    extra = f"  {theirs[name][start][1]:.3f}" if run else ""
                    print(f"    {start:5.1f}  {points:3d}  {rmse:.3f}{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
