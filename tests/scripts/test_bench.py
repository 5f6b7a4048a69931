#!/usr/bin/python3
"""Parsing and report logic of scripts/bench.py (no solver runs, no timing assertions)."""
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
import bench  # noqa: E402

TIME_V = """\tCommand being timed: "build/bin/bfsph-solve runs/x --threads 2"
\tUser time (seconds): 10.51
\tMaximum resident set size (kbytes): 285824
\tExit status: 0
"""

PREPROCESS = """bfsph-preprocess: geometries/cadam_bump/case.toml
  water: area 12.68 m2 (area/dx^2 = 7927)
  particles: 8055 fluid, 1026 wall, 2070 dummy; dx = 0.04 m, support 0.12 m, 3 wall layers
"""

PERF = """# Samples: 12K of event 'cpu-clock:ppp'
#
    41.20%  bfsph-solve  libbfsph_solver.so  [.] Eigen::IncompleteLUT<double, int>::factorize
     7.05%  bfsph-solve  [kernel.kallsyms]   [k] clear_page_erms
     0.40%  bfsph-solve  libc.so.6           [.] __memmove_avx_unaligned_erms
"""


def fake_size(case, dx, fluid, total, s1, s2, rss, ppe_share=0.7):
    runs = {}
    for t, s in (("1", s1), ("2", s2)):
        runs[t] = {"seconds_per_step": s, "seconds_per_particle_step": s / total,
                   "ppe_share": ppe_share, "max_rss_bytes": rss, "ppe_iterations_mean": 5.5}
    return {"case": case, "dx": dx, "particles": {"fluid": fluid, "total": total},
            "runs": runs, "case_end_time": 40.0,
            "omp_efficiency": {"operators": s1 / (2 * s2), "ppe_assembly": 0.9},
            "projection": {"window_wall_seconds": 100.0, "window_dt_mean": 0.01,
                           "cfl_wall_seconds": 1200.0, "front_speed": 5.4, "cfl_dt": 7e-4}}


class Parsing(unittest.TestCase):
    def test_max_rss(self):
        self.assertEqual(bench.parse_max_rss_bytes(TIME_V), 285824 * 1024)
        with self.assertRaises(ValueError):
            bench.parse_max_rss_bytes("no such line")

    def test_particle_counts(self):
        self.assertEqual(bench.parse_particle_counts(PREPROCESS),
                         {"fluid": 8055, "wall": 1026, "dummy": 2070, "total": 11151})
        with self.assertRaises(ValueError):
            bench.parse_particle_counts("particles: many")

    def test_phase_seconds(self):
        self.assertEqual(bench.phase_seconds("neighbours\nppe_solve\n", [1, 2.5]),
                         {"neighbours": 1.0, "ppe_solve": 2.5})
        with self.assertRaises(ValueError):
            bench.phase_seconds("neighbours", [1, 2])

    def test_perf_report(self):
        rows = bench.parse_perf_report(PERF)
        self.assertEqual(len(rows), 3)
        self.assertEqual(rows[0]["percent"], 41.2)
        self.assertEqual(rows[0]["dso"], "libbfsph_solver.so")
        self.assertIn("IncompleteLUT", rows[0]["symbol"])
        self.assertEqual(rows[1]["symbol"], "clear_page_erms")

    def test_perf_children(self):
        text = ("    98.42%     0.00%  [.] main                 -      -\n"
                "    52.89%     0.00%  [.] bfsph::solver::PpeSolver::solve     -      -\n"
                "    31.35%     0.00%  [k] asm_exc_page_fault\n"
                "    31.87%    24.87%  [.] Eigen::IncompleteLUT<double, int>::factorize<X>\n")
        rows = bench.parse_perf_children(text)
        self.assertEqual([r["symbol"] for r in rows],
                         ["bfsph::solver::PpeSolver::solve", "asm_exc_page_fault",
                          "Eigen::IncompleteLUT<double, int>::factorize<X>"])
        self.assertEqual((rows[2]["children"], rows[2]["self"]), (31.87, 24.87))

    def test_saved_results_know_how_often_they_were_repeated(self):
        size = {"runs": {"1": {"repeats": 2}, "2": {"repeats": 2}}}
        self.assertEqual(bench.saved_repeats(size), 2)
        size["runs"]["2"]["repeats"] = 1  # one thread count measured with --repeat 1
        self.assertEqual(bench.saved_repeats(size), 1)
        self.assertEqual(bench.saved_repeats({"runs": {"1": {}}}), 1)  # before --repeat
        self.assertEqual(bench.saved_repeats({"solver": "umfpack", "repeats": 3}), 3)
        self.assertEqual(bench.saved_repeats({"solver": "umfpack"}), 1)

    def test_reusing_variants_measure_whole_reuse_cycles(self):
        self.assertEqual(bench.solver_steps("bicgstab_ilu0", 3), 3)
        self.assertEqual(bench.solver_steps("bicgstab_amg+amg_reuse_steps=4", 2), 4)
        self.assertEqual(bench.solver_steps("bicgstab_amg+amg_reuse_steps=4", 5), 8)
        self.assertEqual(bench.solver_steps("bicgstab_amg", 3, amg_reuse_default=4), 4)
        self.assertEqual(bench.solver_steps("bicgstab_amg+amg_reuse_steps=1", 3, 4), 3)
        self.assertEqual(bench.solver_steps("bicgstab_ilu0", 3, 4), 3)

    def test_integer_default_from_the_parameter_listing(self):
        listing = ("[time]  — time stepping\n"
                   "  amg_reuse_steps  (integer in [1, 9], default 7)\n"
                   "[ppe]  — pressure Poisson equation\n"
                   "  max_iterations  (integer in [1, 100000], default 1000)\n"
                   "      iteration limit\n"
                   "  amg_reuse_steps  (integer in [1, 100], default 4)\n")
        self.assertEqual(bench.parse_integer_default(listing, "ppe", "amg_reuse_steps"), 4)
        with self.assertRaises(ValueError):
            bench.parse_integer_default(listing, "ppe", "alpha")

    def test_solver_variant_sets(self):
        self.assertEqual(bench.solver_sets("umfpack"), ['ppe.solver="umfpack"'])
        self.assertEqual(bench.solver_sets("bicgstab_amg+amg_reuse_steps=4"),
                         ['ppe.solver="bicgstab_amg"', "ppe.amg_reuse_steps=4"])

    def test_solver_targets_for_a_non_default_solver(self):
        def row(case, dx, fluid, total, s_step, solve, asm=0.01):
            return {"case": case, "dx": dx, "fluid": fluid, "total": total, "solver": "amg",
                    "tolerance": 1e-8, "seconds_per_step": s_step,
                    "ppe_solve_seconds_per_step": solve, "ppe_assembly_seconds_per_step": asm}
        report = {"threads_all": 2, "default_solver": "ilu0", "sizes": [
                      {"case": "cadam_bump", "dx": 0.02, "runs": {"2": {"seconds_per_step": 0.2}},
                       "projection": {"cfl_wall_seconds": 1000.0}}],
                  "solver_comparison": [
                      row("cadam_bump", 0.04, 8000, 10000, 0.02, 0.01),
                      row("cadam_bump", 0.02, 32000, 40000, 0.1, 0.03),
                      row("cadam_bump", 0.01, 120000, 140000, 0.35, 0.1, 0.05),
                      row("bench_basin", 0.01, 980000, 1000000, 2.4, 1.0),
                      dict(row("cadam_bump", 0.04, 8000, 10000, 0.5, 0.4), solver="ilu0")]}
        rows = {r["target"]: r for r in bench.solver_targets(report)}
        cost = rows["per-particle cost change < 30 %, `amg`"]
        self.assertAlmostEqual(cost["value"], 2.4 / 1e6 / (0.02 / 1e4) - 1)  # +20 %
        self.assertTrue(cost["met"])
        share = rows["PPE share <= 50 % at 10^5, `amg`"]
        self.assertAlmostEqual(share["value"], 0.15 / 0.35)
        cadam = rows["projected CADAM dx = 0.02 run < 10 min, `amg`"]
        self.assertAlmostEqual(cadam["value"], 1000.0 * 0.1 / 0.2)
        self.assertTrue(cadam["met"])
        self.assertFalse(any("`ilu0`" in t for t in rows))  # the default has its own rows

    def test_solver_choices(self):
        text = ("[time]  — time integration\n"
                "  solver  (one of not | this, default \"not\")\n"
                "[ppe]  — pressure Poisson equation\n"
                "  alpha  (real in [0.0, 1.0], default 0.01)\n"
                "  solver  (one of bicgstab_ilut | bicgstab_ilu0 | umfpack, default \"bicgstab_ilut\")\n")
        self.assertEqual(bench.parse_solver_choices(text),
                         ["bicgstab_ilut", "bicgstab_ilu0", "umfpack"])
        self.assertEqual(bench.parse_solver_choices(text, default=True), "bicgstab_ilut")
        with self.assertRaises(ValueError):
            bench.parse_solver_choices("[ppe]\n  alpha  (real)\n")

    def test_later_steps_leave_out_the_first_step_of_the_process(self):
        # 3 steps: the first (allocating) one is slow; the figures are the means of steps 2 and 3.
        m = {"threads": 2, "steps": 3, "wall_seconds": 9.0, "process_seconds": 10.0,
             "phases": {"neighbours": 1.4, "ppe_solve": 5.0, "output": 0.7},
             "step_wall_seconds": [5.0, 1.0, 1.5],
             "step_phase_seconds": {"neighbours": [1.0, 0.2, 0.2], "ppe_solve": [3.0, 0.6, 1.0],
                                    "output": [0.0, 0.0, 0.1]},
             "log_dt": [1e-4, 0.01, 0.02], "log_ppe_iterations": [9, 2, 4],
             "log_ppe_residual": [1e-9] * 3, "max_rss_bytes": 300}
        d = bench.later_steps(m)
        self.assertEqual(d["steps"], 2)
        self.assertAlmostEqual(d["phases_per_step"]["neighbours"], 0.2)
        self.assertAlmostEqual(d["phases_per_step"]["ppe_solve"], 0.8)
        self.assertAlmostEqual(d["phases_per_step"]["output"], 0.05)
        self.assertAlmostEqual(d["seconds_per_step"], ((1.0 - 0.0) + (1.5 - 0.1)) / 2)
        # outside the named phases: step 2 1.0 - 0.8 = 0.2, step 3 1.5 - 1.3 = 0.2
        self.assertAlmostEqual(d["phases_per_step"]["other"], 0.2)
        self.assertAlmostEqual(d["checkpoint_seconds"], 0.6)  # the output after the last step
        # start-up to the end of the first step: the process less the later steps and the closing
        # checkpoint (10 - 2.5 - 0.6)
        self.assertAlmostEqual(d["first_steps_process_seconds"], 6.9)
        self.assertAlmostEqual(d["dt_mean"], 0.015)
        self.assertEqual((d["ppe_iterations_mean"], d["ppe_iterations_max"]), (3.0, 4))
        self.assertEqual(d["max_rss_bytes"], 300)
        with self.assertRaises(ValueError):
            bench.later_steps(dict(m, step_wall_seconds=[5.0]))

    def test_memory_table_splits_the_peak_by_phase(self):
        run1 = {"peak_rss_start_bytes": 1000 * 10, "peak_raise_bytes": {"neighbours": 400 * 10,
                                                                         "ppe_solve": 600 * 10}}
        size = {"case": "cadam_bump", "dx": 0.02, "particles": {"fluid": 8, "total": 10},
                "runs": {"1": run1, "2": {}}}
        lines = bench.memory_table({"sizes": [size, dict(size, runs={"1": {}})]})
        rows = [l for l in lines if l.startswith("| cadam_bump")]
        self.assertEqual(len(rows), 1)  # a size measured without the split has no row
        cells = [c.strip() for c in rows[0].split("|")[1:-1]]
        # before, neighbours, operators, assembly, solve, shifting, output, other, peak
        self.assertEqual(cells[3:12], ["1000", "400", "0", "0", "600", "0", "0", "0", "2000"])
        self.assertEqual(bench.memory_table({"sizes": []}), [])

    def test_results_of_an_older_method_are_not_taken_for_current_ones(self):
        old = {"runs": {"1": {"process_seconds": [3.0, 9.0]}}}  # the difference of two restarts
        self.assertNotEqual(bench.method_of(old), bench.METHOD)
        self.assertEqual(bench.method_of({"method": bench.METHOD, "runs": {}}), bench.METHOD)

    def test_fastest_of_repeated_runs(self):
        def run(tag, wall, output):
            return {"tag": tag, "threads": 1, "process_seconds": sum(wall) + 1,
                    "wall_seconds": sum(wall), "phases": {},
                    "step_wall_seconds": wall, "step_phase_seconds": {"output": output},
                    "log_dt": [0.01] * 3, "log_ppe_iterations": [1] * 3,
                    "log_ppe_residual": [0.0] * 3}
        # The first step does not count: "slow" is fastest overall but slowest after it.
        runs = [run("slow", [1.0, 2.0, 2.0], [0, 0, 0]),
                run("fast", [9.0, 2.0, 2.5], [0, 0.5, 1.0]),  # 1.5 + 1.5 s compute
                run("mid", [3.0, 1.6, 1.6], [0, 0, 0])]
        self.assertEqual(bench.fastest(runs)["tag"], "fast")

    def test_sizes_argument(self):
        self.assertEqual(bench.parse_sizes("cadam_bump:0.04:2:4,bench_basin:0.01:1:1"),
                         [("cadam_bump", 0.04, 2, 4), ("bench_basin", 0.01, 1, 1)])


class Targets(unittest.TestCase):
    def test_rows_follow_the_numbers(self):
        sizes = [fake_size("bench_basin", 0.08, 15744, 19782, 1.0, 0.6, 100 * 2**20),
                 fake_size("cadam_bump", 0.02, 32244, 38412, 2.0, 1.2, 300 * 2**20, 0.4),
                 fake_size("cadam_bump", 0.01, 128976, 140000, 8.0, 5.0, 900 * 2**20, 0.45),
                 fake_size("bench_basin", 0.01, 987500, 1019678, 80.0, 40.0, 6 * 2**30)]
        rows = bench.targets({"sizes": sizes, "threads_all": 2})
        cost = next(r for r in rows if r["target"].startswith("per-particle"))
        # same case at both ends: bench_basin 0.08 -> 0.01
        self.assertAlmostEqual(cost["value"], (80 / 1019678) / (1 / 19782) - 1)
        self.assertFalse(cost["met"])
        ppe = next(r for r in rows if r["target"].startswith("PPE"))
        self.assertEqual(ppe["value"], 0.45)  # cadam 0.01 is nearest 1e5
        self.assertTrue(ppe["met"])
        mem = next(r for r in rows if r["target"].startswith("peak memory"))
        self.assertAlmostEqual(mem["value"], 6 * 2**30 / 987500)
        self.assertFalse(mem["met"])
        proj = next(r for r in rows if r["target"].startswith("projected"))
        self.assertEqual(proj["value"], 1200.0)
        self.assertFalse(proj["met"])
        omp = [r for r in rows if r["target"].startswith("OpenMP")]
        self.assertEqual(len(omp), 2)
        self.assertAlmostEqual(omp[0]["value"], min(8 / 10, 80 / 80))  # operators, sizes >= 5e4
        self.assertTrue(omp[0]["met"])



class Bounds(unittest.TestCase):
    def test_real_runs_are_the_completed_runs_of_one_process(self):
        import tempfile
        import h5py
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)

            def make(folder, status, steps, process_steps, dx=0.02, end=40.0):
                (root / folder).mkdir()
                with h5py.File(root / folder / "run.h5", "w") as f:
                    f.attrs.update(status=status, steps=steps, process_steps=process_steps,
                                   end_time=end, wall_seconds=600.0, process_threads=2,
                                   started="2026-12-22T05:24:00Z")
                    f["timing/names"] = "neighbours\nppe_solve\nother"
                    f["timing/seconds"] = [60.0, 300.0, 0.0]
                    f["case"] = (f'[particles]\ndx = {dx}\n[time]\ncfl = 0.3\n'
                                 '[physics]\nfriction = "manning"\n')
                    f["log/ppe_iterations"] = [6, 8]
            make("cadam_bump-0.02-manning-cfl0.3", "completed", 30000, 30000)
            make("cadam_bump-0.02-parts", "completed", 30000, 1000)  # a restarted last part
            make("cadam_bump-0.02-stopped", "interrupted", 3000, 3000)
            make("cadam_bump-0.04", "completed", 9000, 9000, dx=0.04)  # another dx
            make("cadam_bump-0.025", "completed", 9000, 9000, dx=0.025)  # a dx the glob matches
            make("cadam_bump-0.02-t5", "completed", 900, 900, end=5.0)  # not to 40 s
            (root / "cadam_bump-0.02-broken").mkdir()
            (root / "cadam_bump-0.02-broken" / "run.h5").write_text("not HDF5")
            runs = bench.real_runs(root)
        self.assertEqual([r["folder"] for r in runs], ["cadam_bump-0.02-manning-cfl0.3"])
        r = runs[0]
        self.assertEqual((r["steps"], r["threads"], r["cfl"], r["friction"]), (30000, 2, 0.3, "manning"))
        self.assertEqual(r["phases"]["ppe_solve"], 300.0)
        self.assertEqual(r["ppe_iterations_mean"], 7.0)

    def test_each_unmet_target_gets_its_profile(self):
        big = fake_size("bench_basin", 0.01, 987500, 1000000, 2.7, 1.9, 2.6e9)
        big["runs"]["1"].update(peak_rss_start_bytes=900e6,
                                peak_raise_bytes={"neighbours": 240e6, "operators": 400e6,
                                                  "ppe_assembly": 330e6, "ppe_solve": 730e6})
        cad = fake_size("cadam_bump", 0.02, 32244, 38412, 0.1, 0.064, 1e8)
        real = {"folder": "cadam_bump-0.02-manning", "started": "2026-12-22T02:23:00Z", "cfl": 0.2,
                "friction": "manning", "threads": 1, "steps": 36000, "wall_seconds": 7200.0,
                "ppe_iterations_mean": 8.0, "phases": {"neighbours": 1000.0, "ppe_solve": 3000.0}}
        report = {"sizes": [cad, big], "threads_all": 2, "real_runs": [real],
                  "targets": [{"target": "peak memory < 1 KiB/particle at 10^6", "met": False},
                              {"target": "projected wall time of the 40 s CADAM run", "met": False}]}
        text = "\n".join(bench.bounds(report))
        self.assertIn("the PPE", text)
        self.assertIn("1060 B", text)  # (330 + 730) MB over 10^6 particles
        row = [l for l in text.splitlines() if l.startswith("| `cadam_bump-0.02-manning`")][0]
        cells = [c.strip() for c in row.split("|")[1:-1]]
        self.assertEqual(cells[5], "36000")
        self.assertEqual(cells[7], "0.2")  # s per step
        self.assertEqual(cells[-3], "0.0167")  # 600 s / 36 000 steps
        self.assertEqual(cells[-2], "12.0")
        self.assertEqual(cells[-1], f"*{12.0 / (0.1 / 0.064):.1f}*")  # projected with the speed-up
        self.assertIn("2.00× the bench's s/step on 1 thread(s), 8.0 PPE iterations a step against 5.5",
                      text)
        # Targets met: nothing to explain.
        for t in report["targets"]:
            t["met"] = True
        self.assertEqual(bench.bounds(report), [])

if __name__ == "__main__":
    unittest.main()
