#!/usr/bin/python3
"""The density-relaxation sweep behind the default ppe.alpha (solver issue): for each alpha,
still water over the bump (the pre-analysis: it must stay at rest) and the flat dam break at
L/dx = 20 through its wall impact (the dynamic check: front error and density drift), each run
through the real three commands. Writes reports/alpha_sweep.md and .json.
Usage: alpha_sweep.py BIN_DIR OUT_DIR [alphas=0,0.001,0.01,0.05,0.2]"""
import argparse, json, os, shutil, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import h5py, numpy as np
from still_water_metrics import metrics

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(bin_dir, case, folder, sets):
    if os.path.exists(folder):
        shutil.rmtree(folder)
    args = [f"{bin_dir}/bfsph-preprocess", f"{ROOT}/geometries/{case}/case.toml", "-o", folder]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    start = time.time()
    solve = subprocess.run([f"{bin_dir}/bfsph-solve", folder, "--threads", "1", "--quiet"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.time() - start
    subprocess.run([f"{bin_dir}/bfsph-postprocess", folder], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    with h5py.File(folder + "/run.h5", "r") as f:
        status = f.attrs["status"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        steps = int(f.attrs["steps"])
    return dict(status=status, steps=steps, wall_s=round(wall, 1),
                error=solve.stderr.strip().splitlines()[-1] if solve.returncode else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\nUsage")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bin_dir", metavar="BIN_DIR",
                        help="folder with bfsph-preprocess, bfsph-solve and bfsph-postprocess")
    parser.add_argument("out_dir", metavar="OUT_DIR", help="folder for the runs")
    parser.add_argument("alphas", metavar="ALPHAS", nargs="?", default="0,0.001,0.01,0.05,0.2",
                        help="comma-separated ppe.alpha values (default 0,0.001,0.01,0.05,0.2)")
    args = parser.parse_args()
    alphas = [float(a) for a in args.alphas.split(",")]
    rows = []
    for alpha in alphas:
        row = dict(alpha=alpha)
        still = f"{args.out_dir}/still_water_bump-a{alpha}"
        row["still"] = run(args.bin_dir, "still_water_bump", still,
                           [f"ppe.alpha={alpha}", "particles.dx=0.04", "time.end=2", "time.output_interval=0.2"])
        m = metrics(still, 0.3)
        row["still"].update(speed=m["speed"], pressure=m["pressure"])
        dam = f"{args.out_dir}/dam_break_flat-a{alpha}"
        row["dam"] = run(args.bin_dir, "dam_break_flat", dam,
                         [f"ppe.alpha={alpha}", "particles.dx=0.0073", "time.end=0.4"])
        with open(dam + "/summary.json") as f:
            s = json.load(f)
        ko = [fr for fr in s.get("fronts", []) if "Koshizuka" in fr["reference_label"]]
        row["dam"].update(front_rmse_ko=ko[0]["rmse_Z"] if ko else None,
                          density_error_last=s["volume_drift"]["density_error_mean_last"])
        speeds = []
        for name in sorted(os.listdir(dam + "/snapshots")):
            with h5py.File(f"{dam}/snapshots/{name}", "r") as f:
                speeds.append(float(np.hypot(f["u"][:], f["v"][:]).max()))
        row["dam"]["max_speed"] = max(speeds)
        rows.append(row)
        print(json.dumps(row), flush=True)

    os.makedirs(f"{ROOT}/reports", exist_ok=True)
    with open(f"{ROOT}/reports/alpha_sweep.json", "w") as f:
        json.dump(rows, f, indent=1)
    lines = ["# Density-relaxation sweep (`ppe.alpha`)", "",
             "`make alpha-sweep` (scripts/alpha_sweep.py; one thread each). Still water over the bump: "
             "dx = 0.04 m, 2 s; dam break: L/dx = 20 (dx = 7.3 mm) to 0.4 s, through the far-wall "
             "impact at 0.25 s. Density error: mean C/C0 - 1 over interior particles at the last "
             "snapshot (positive = compressed). Front RMSE in Z against Koshizuka & Oka (9 points).", "",
             "| alpha | still: max speed / sqrt(gH) | still: max pressure error / rho g H | dam: status | dam: steps | dam: front RMSE Z | dam: density error | dam: max speed [m/s] | dam: wall [s] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        d, w = r["dam"], r["still"]
        rmse = f"{d['front_rmse_ko']:.3f}" if d["front_rmse_ko"] is not None else "-"
        lines.append(f"| {r['alpha']:g} | {w['speed']:.2e} | {w['pressure']:.2e} | {d['status'][:40]} | "
                     f"{d['steps']} | {rmse} | {d['density_error_last']:+.4f} | {d['max_speed']:.2f} | {d['wall_s']} |")
    with open(f"{ROOT}/reports/alpha_sweep.md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
