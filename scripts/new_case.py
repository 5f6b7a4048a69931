#!/usr/bin/python3
"""Scaffold a new case from a bed file: geometries/NAME/{bed.<ext>, case.toml, README.md}.

Usage: new_case.py NAME BED [--geometries DIR] [--preprocess BIN]   (what `make new-case` runs)

BED is a profile table (.csv .txt .dat .xy .xyz: x, z in metres; read here with the
preprocessor's rules) or a CAD model (.geo .step .stp .brep .iges .igs .msh: its extent is read by
`bfsph-preprocess --print-bed-extent`, so build first). The case gets
  - geometry.x_min / x_max = the bed's first / last x,
  - particles.dx = the length over n columns, 100 <= n <= 200, with the fewest significant digits
    (ties: n nearest 150), so that dx divides x_max - x_min,
  - one still-water [[fluid]] level at the bed's lowest point + 40 % of its relief (a flat bed:
    10 % of the length), over the whole domain (the preprocessor clips it by the bed),
  - three [[gauge]]s at 1/4, 1/2 and 3/4 of the domain,
every value commented with what to edit. An existing NAME is refused; the folder is written under a
temporary name and renamed, so an error leaves nothing behind.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

TABLE = {".csv", ".txt", ".dat", ".xy", ".xyz"}
CAD = {".geo", ".step", ".stp", ".brep", ".iges", ".igs", ".msh"}
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


class CaseError(Exception):
    pass


def parse_number(text):
    """A number as std::from_chars reads it (plus a leading '+'), else None."""
    if text.startswith("+"):
        text = text[1:]
    if not re.fullmatch(r"-?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?|-?(inf|infinity|nan)", text,
                        re.IGNORECASE):
        return None
    return float(text)


def read_table(path):
    """(x, z) of a profile table, the rules of preprocess/bed_profile_table.cpp: '#' comments,
    comma/semicolon/tab/blank separators, one optional header line before the data."""
    xs, zs, header_allowed = [], [], True
    with open(path, errors="replace") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0]
            fields = [t for t in re.split(r"[,;\s]+", line.strip()) if t]
            if not fields:
                continue
            x = parse_number(fields[0])
            z = parse_number(fields[1]) if len(fields) >= 2 else None
            if x is None or z is None:
                if header_allowed and x is None:
                    header_allowed = False
                    continue
                raise CaseError(f"{path}:{number}: expected two numbers \"x, z\" (metres), got "
                                f"\"{line.rstrip()}\"")
            header_allowed = False
            if not (math.isfinite(x) and math.isfinite(z)):
                raise CaseError(f"{path}:{number}: non-finite value in the bed profile")
            if xs and x <= xs[-1]:
                raise CaseError(f"{path}:{number}: the bed is not a function of x: x = {x:g} does "
                                f"not lie to the right of the previous point (x = {xs[-1]:g})")
            xs.append(x)
            zs.append(z)
    if len(xs) < 2:
        raise CaseError(f"{path}: the bed profile needs at least two points, found {len(xs)}")
    return xs, zs


def cad_extent(path, preprocess):
    if not (preprocess and os.access(preprocess, os.X_OK)):
        raise CaseError(f"reading a CAD bed needs bfsph-preprocess ({preprocess}): run "
                        f"`make build` first")
    r = subprocess.run([preprocess, "--print-bed-extent", path], capture_output=True, text=True)
    if r.returncode != 0:
        raise CaseError(r.stderr.strip() or f"{preprocess} --print-bed-extent failed")
    values = dict(line.split(" = ") for line in r.stdout.splitlines() if " = " in line)
    return {k: float(values[k]) for k in ("x_min", "x_max", "z_min", "z_max", "points")}


def significant(v, digits):
    return float(f"{v:.{digits}g}")


def divides(dx, length):
    cells = length / dx
    return abs(cells - round(cells)) <= 1e-9 * max(1.0, cells)


def choose_dx(length):
    """dx = length / n, 100 <= n <= 200, fewest significant digits, then n nearest 150."""
    best = None
    for n in range(100, 201):
        for digits in range(1, 7):
            dx = significant(length / n, digits)
            columns = round(length / dx)
            if 100 <= columns <= 200 and divides(dx, length):
                key = (digits, abs(columns - 150), columns)
                if best is None or key < best[0]:
                    best = (key, dx, columns)
                break
    if best is None:  # no short spacing divides this length: the exact one, 12 digits
        return significant(length / 150, 12), 150
    return best[1], best[2]


def num(v):
    """Shortest text of a float rounded to 12 significant digits (no 0.30000000000000004)."""
    return repr(significant(v, 12))


def level_for(z_min, z_max, length):
    relief = z_max - z_min
    if relief <= 0:
        return significant(z_min + 0.1 * length, 6), "the bed is flat: 10 % of the length"
    decimals = max(0, 2 - math.floor(math.log10(relief)))
    return round(z_min + 0.4 * relief, decimals), "bed minimum + 40 % of its relief"


def kv(key, value, comment):
    """`key = value` with its comment in column 29, as in the library's case files."""
    text = f"{key} = {value}"
    return f"{text}{' ' * max(1, 28 - len(text))}# {comment}"


def case_toml(name, bed_name, source, ext, info):
    x_min, x_max, z_min, z_max = info["x_min"], info["x_max"], info["z_min"], info["z_max"]
    length = x_max - x_min
    dx, n = choose_dx(length)
    level, level_why = level_for(z_min, z_max, length)
    slope = info.get("max_slope")
    raw = (f"# Raw profile: {info['points']:.0f} points, spacing {info['spacing']:.3g} m on "
           f"average, largest point-to-point slope {slope:.3g}." if slope is not None else
           f"# CAD bed: extent read from {info['points']:.0f} samples (bfsph-preprocess "
           f"--print-bed-extent); the preprocessor samples every dx/8.")
    gauges = "\n".join(f"""
[[gauge]]                   # water depth over time -> runs/<case>-<dx>/gauges.csv, plots/
name = "G{k}"
{kv("x", num(x_min + k * length / 4), f"{k}/4 of the domain; move it where you measure")}""" for k in (1, 2, 3))
    return f"""# {name}: scaffolded by `make new-case` from {source}. Every value is a first guess:
# edit it, then `make case NAME={name}` (see README.md and `bfsph-preprocess --list-parameters`).
{raw}
[case]
name = "{name}"
description = "still water over the bed {bed_name} (scaffold: say what this case tests)"

[geometry]
{kv("bottom", '"' + bed_name + '"', "copied from " + os.path.basename(source))}
{kv("x_min", num(x_min), "side walls [m]: the bed's first and last x; a narrower")}
{kv("x_max", num(x_max), "  range is fine (then change particles.dx to divide it)")}
height = 0.0                # side-wall height above the bed [m]; 0 = twice the deepest water
smoothing_length = 0.0      # a surveyed profile with noise or kinks: a few survey spacings [m]
max_slope = 1.0             # steeper smoothed beds are refused
{kv("bottom_group", '"bottom"', "the CAD physical group of the bed curves") + chr(10) if ext in CAD else ''}
[particles]
{kv("dx", num(dx), f"{n} columns; must divide x_max - x_min (coarser runs faster)")}

[time]
end = 1.0                   # simulated time [s]; `make case TEND=...` overrides it
output_interval = 0.1       # one snapshot (and gauge sample) every ... [s]

[[fluid]]                   # still water at this level [m] ({level_why});
type = "level"              # clipped by the bed: replace by your initial water (a reservoir:
{kv("level", num(level), 'x0/x1 = its extent; or type = "polygon", points = [[x, y], ...])')}
x0 = {num(x_min)}
x1 = {num(x_max)}
{gauges}

# Measurements to compare with (summary.json then has the RMSE, `make report` the table):
# [[reference]]
# quantity = "gauge_depth"
# gauge = "G2"
# file = "reference/G2.csv"   # t_s,depth_m
# label = "measured"
"""


def readme(name, bed_name, source):
    return f"""# {name} — (one line: what this case tests)

**What it tests:** (the flow, and what a correct result looks like).

**Numbers:** the bed `{bed_name}` is {os.path.basename(source)} as given (say where it comes
from: survey, paper, drawing); `case.toml` was scaffolded by `make new-case` — name the source of
every number you change in it here.

## Results

| stage | command | result |
|---|---|---|
| preprocess | `bfsph-preprocess geometries/{name}/case.toml -o OUT` | (fluid particles; max \\|h′\\|; max \\|h − h_input\\|) |
| solve | `make case NAME={name} TEND=...` (threads, this machine; steps, wall time) | (status; runs/{name}-<dx>-t<end>/summary.json) |
| gauges | `runs/{name}-<dx>-t<end>/plots/` | (depth at G1 G2 G3; RMSE against the references) |
"""


def scaffold(name, bed, geometries, preprocess):
    if not NAME_RE.match(name or ""):
        raise CaseError(f"NAME \"{name}\": use letters, digits, '_', '-' or '.', starting with a "
                        f"letter or digit")
    target = os.path.join(geometries, name)
    if os.path.lexists(target):
        raise CaseError(f"{target} already exists: choose another NAME (nothing was changed)")
    if not os.path.isfile(bed):
        raise CaseError(f"{bed}: no such bed file")
    ext = os.path.splitext(bed)[1].lower()
    if ext in TABLE:
        xs, zs = read_table(bed)
        slopes = [abs((zs[k + 1] - zs[k]) / (xs[k + 1] - xs[k])) for k in range(len(xs) - 1)]
        info = dict(x_min=xs[0], x_max=xs[-1], z_min=min(zs), z_max=max(zs), points=len(xs),
                    spacing=(xs[-1] - xs[0]) / (len(xs) - 1), max_slope=max(slopes))
    elif ext in CAD:
        info = cad_extent(bed, preprocess)
    else:
        raise CaseError(f"{bed}: unsupported bed file extension \"{ext}\" (profiles: "
                        f"{' '.join(sorted(TABLE))}; CAD: {' '.join(sorted(CAD))})")
    if not info["x_max"] > info["x_min"]:
        raise CaseError(f"{bed}: the bed has no extent in x")
    bed_name = "bed" + ext
    os.makedirs(geometries, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=f".{name}.new-", dir=geometries)
    try:
        shutil.copyfile(bed, os.path.join(tmp, bed_name))
        with open(os.path.join(tmp, "case.toml"), "w") as f:
            f.write(case_toml(name, bed_name, bed, ext, info))
        with open(os.path.join(tmp, "README.md"), "w") as f:
            f.write(readme(name, bed_name, bed))
        os.chmod(tmp, 0o755)
        if os.path.lexists(target):
            raise CaseError(f"{target} appeared meanwhile: nothing was changed")
        os.rename(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return target, info


def main(argv=None):
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("name")
    p.add_argument("bed")
    p.add_argument("--geometries", default=os.path.join(here, "geometries"))
    p.add_argument("--preprocess", default=os.path.join(here, "build", "bin", "bfsph-preprocess"))
    a = p.parse_args(argv)
    try:
        target, info = scaffold(a.name, a.bed, a.geometries, a.preprocess)
    except (CaseError, OSError) as e:
        print(f"new-case: error: {e}", file=sys.stderr)
        return 1
    print(f"new-case: wrote {target}/ (case.toml, README.md, the bed) for x in "
          f"[{num(info['x_min'])}, {num(info['x_max'])}] m, bed z in "
          f"[{num(info['z_min'])}, {num(info['z_max'])}] m")
    print(f"new-case: edit {target}/case.toml, then `make case NAME={a.name}`")
    return 0


if __name__ == "__main__":
    sys.exit(main())
