#!/usr/bin/python3
"""scripts/report.py on a synthetic runs folder: the table rows, the missing and failed runs, the
cavity block, the plot (a real PNG with both resolutions) and that a rerun gives the same file."""
import json, os, subprocess, sys, tempfile, unittest

REPORT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "report.py")


def summary(case, particles, steps, wall, rmse, status="completed", last=1.0, rmse_top=None,
            **extra):
    """A summary.json; with rmse_top, as the postprocessor writes it since the gauges have two
    depths (vol: rmse_m, top: rmse_top_m), else as before (one rmse_m)."""
    s = {"case": case, "status": status, "snapshots": 11, "first_time_s": 0, "last_time_s": last,
         "fluid_particles": particles, "steps": steps, "wall_seconds": wall,
         "particle_steps_per_second": particles * steps / wall, "ppe_solve_share": 0.25,
         "gauges": [{"name": "G1", "x_m": 1.0, "max_depth_m": 0.2, "arrival_sim_s": 0.5,
                     "reference_label": "measured", "reference_file": "r.csv",
                     "reference_points": 10, "rmse_m": rmse, "mean_diff_m": 0.0,
                     "arrival_exp_s": 0.5},
                    {"name": "G2", "x_m": 2.0, "max_depth_m": 0.1, "arrival_sim_s": None}],
         "column_width_m": None, "fronts": []}
    if rmse_top is not None:
        s["gauges"][0].update(depth_definition="vol", rmse_top_m=rmse_top, mean_diff_top_m=0.01)
    s.update(extra)
    return s


class ReportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = cls.tmp.name
        runs, geo = os.path.join(root, "runs"), os.path.join(root, "geometries")
        for name, s in [("flume-0.02-t1", summary("flume", 1000, 50, 2.0, 0.012)),
                        ("flume-0.01-t1", summary("flume", 4000, 100, 16.0, 0.006)),
                        ("cavity-0.01-t1", summary("cavity", 900, 10, 1.0, 0.1,
                                                status="failed: NaN at step 10", last=0.2,
                                                cavity={"u_rmse_vs_ghia": 0.05, "Re": 100}))]:
            os.makedirs(os.path.join(runs, name))
            with open(os.path.join(runs, name, "summary.json"), "w") as f:
                json.dump(s, f)
        os.makedirs(os.path.join(runs, "flume-0.005-t1"))  # preprocessed at most: no summary
        # Runs continued from their checkpoint: run.h5's attributes time only the last part; its
        # /monitors/processes records every process (start step, steps, threads, wall time).
        import h5py
        for name, processes in [
                ("basin-0.1-t1", [(0, 40, 2, 30.0), (40, 40, 1, 1.0)]),
                # the first part was killed: no record, the restart starts past step 0
                ("basin-0.2-t1", [(40, 40, 2, 1.0)])]:
            os.makedirs(os.path.join(runs, name))
            with open(os.path.join(runs, name, "summary.json"), "w") as f:
                json.dump(summary("basin", 500, 80, 1.0, 0.02,
                                  rmse_top=0.03 if name == "basin-0.1-t1" else None), f)
            with h5py.File(os.path.join(runs, name, "run.h5"), "w") as f:
                g = f.create_group("monitors/processes")
                for k, key in enumerate(("start_step", "steps", "threads", "wall_seconds")):
                    g[key] = [p[k] for p in processes]
        for case in ("flume", "unrun_case", "cavity"):
            os.makedirs(os.path.join(geo, case))
            open(os.path.join(geo, case, "case.toml"), "w").close()
        # Case READMEs: a marked block is the batch's table; no markers or no runs: untouched.
        cls.readme_text = {
            "flume": "# flume\n\nintro\n<!-- make report: begin -->\nold numbers\n"
                     "<!-- make report: end -->\n\nhistory 0.123\n",
            "unrun_case": "# u\n<!-- make report: begin -->\nkept\n<!-- make report: end -->\n",
            "cavity": "# cavity\nno markers here\n"}
        for case, text in cls.readme_text.items():
            with open(os.path.join(geo, case, "README.md"), "w") as f:
                f.write(text)
        # The batch of flume (`make cases`): its validation.runs; the top README's marked block.
        with open(os.path.join(geo, "flume", "validation.runs"), "w") as f:
            f.write("# DX TEND TAG\n0.01 1 -\n0.02 1 -   # coarse\n0.005 1 -\n0.04 1 -\n0.02 - x\n")
        cls.top_readme = os.path.join(root, "README.md")
        with open(cls.top_readme, "w") as f:
            f.write("# top\n\n<!-- make report: begin -->\nold\n<!-- make report: end -->\nend\n")
        cls.geo = geo
        cls.out = os.path.join(root, "reports")
        cls.cmd = [sys.executable, REPORT, "--runs", runs, "--geometries", geo, "--out", cls.out]
        subprocess.run(cls.cmd, check=True, capture_output=True)
        with open(os.path.join(cls.out, "validation.md")) as f:
            cls.md = f.read()
        cls.rows = {line.split("|")[-2].strip(): [c.strip() for c in line.split("|")[1:-1]]
                    for line in cls.md.splitlines() if line.startswith("| ") and "`" in line}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def row(self, folder):
        return next(v for k, v in self.rows.items() if k == f"`{folder}`")

    def test_completed_rows(self):
        case, dx, tend, particles, steps, wall, threads, rate, ppe, status, metric, _ = \
            self.row("flume-0.02-t1")
        self.assertEqual((case, dx, tend, particles, steps, wall), ("flume", "0.02", "1",
                                                                    "1 000", "50", "2.0"))
        self.assertEqual((rate, ppe, status), ("25 000", "25 %", "completed"))
        self.assertIn("gauge G1 RMSE vs measured = 0.012 m", metric)
        self.assertIn("gauge G2: no reference", metric)
        self.assertIn("gauge G1 RMSE vs measured = 0.006 m", self.row("flume-0.01-t1")[10])

    def test_both_gauge_depths_and_an_older_summary(self):
        metric = self.row("basin-0.1-t1")[10]
        self.assertIn("gauge G1 RMSE (vol) vs measured = 0.02 m", metric)
        self.assertIn("gauge G1 RMSE (top) vs measured = 0.03 m", metric)
        # An older summary.json (no rmse_top_m) keeps its one RMSE, with no definition claimed.
        older = self.row("basin-0.2-t1")[10]
        self.assertIn("gauge G1 RMSE vs measured = 0.02 m", older)
        self.assertNotIn("(vol)", older)
        self.assertNotIn("(top)", older)

    def test_rows_sorted_coarse_first(self):
        order = [k for k in self.rows if "flume-" in k]
        self.assertEqual([k.split("`")[1] for k in order],
                         ["flume-0.02-t1", "flume-0.01-t1", "flume-0.005-t1"])

    def test_missing_and_failed_runs_are_listed(self):
        self.assertIn("no summary.json", self.row("flume-0.005-t1")[9])
        self.assertEqual(self.row("flume-0.005-t1")[1], "0.005")  # from the folder name
        failed = self.row("cavity-0.01-t1")
        self.assertIn("**failed: NaN at step 10 (only to t = 0.2 s)**", failed[9])
        self.assertIn("cavity u_rmse_vs_ghia = 0.05", failed[10])
        self.assertIn("cavity Re = 100", failed[10])
        self.assertIn("`unrun_case`: no folder", self.md)
        self.assertIn("**Run folders:** 6 (4 completed to their end time, 2 missing, failed or "
                      "incomplete)", self.md)

    def test_a_restarted_run_sums_its_parts(self):
        _, _, _, particles, steps, wall, threads, rate, _, status, metric, _ = \
            self.row("basin-0.1-t1")
        # 500 fluid particles x (40 + 40) steps / (30 + 1) s
        self.assertEqual((particles, steps, wall, threads, rate, status),
                         ("500", "80", "31.0", "1/2", "1 290", "completed"))
        self.assertIn("wall time of the 2 parts in run.h5 summed", metric)

    def test_a_restart_after_a_killed_part_shows_no_wall_time(self):
        _, _, _, particles, steps, wall, threads, rate, _, status, metric, _ = \
            self.row("basin-0.2-t1")
        self.assertEqual((particles, steps, wall, threads, rate), ("500", "80", "—", "2", "—"))
        self.assertIn("a process left no record", metric)
        with open(os.path.join(self.out, "plots", "basin.dat")) as f:  # basin-0.1's points alone
            points = [l.split() for l in f if l.strip() and not l.startswith("#")]
        self.assertEqual(points, [["31", "0.02", "0.1"], ["31", "0.03", "0.1"]])  # vol, top

    def readme(self, case):
        with open(os.path.join(self.geo, case, "README.md")) as f:
            return f.read()

    def test_the_case_readme_block_is_the_batch_table(self):
        text = self.readme("flume")
        self.assertTrue(text.startswith("# flume\n\nintro\n<!-- make report: begin -->\n"))
        self.assertTrue(text.endswith("<!-- make report: end -->\n\nhistory 0.123\n"))
        self.assertNotIn("old numbers", text)
        rows = [l for l in text.splitlines() if l.startswith("| 0.0")]
        self.assertEqual(len(rows), 3)  # flume-0.02, -0.01 and the unsolved -0.005
        self.assertIn("| 0.02 | 1 | 1 000 | 50 | 2.0 |", rows[0])
        self.assertTrue(rows[0].endswith("| `flume-0.02-t1` |"), rows[0])  # named, not linked
        self.assertNotIn("](", text)

    def test_the_top_readme_block_is_one_row_per_batch_run(self):
        with open(self.top_readme) as f:
            text = f.read()
        self.assertTrue(text.startswith("# top\n\n<!-- make report: begin -->\nWritten by"))
        self.assertTrue(text.endswith("<!-- make report: end -->\nend\n"))
        self.assertIn("[`reports/validation.md`](reports/validation.md)", text)
        rows = [[c.strip() for c in l.split("|")[1:-1]] for l in text.splitlines()
                if l.startswith("| flume")]
        # the batch's folders that exist, coarse first; flume-0.04-t1 was never made
        self.assertEqual([r[1] for r in rows], ["0.02", "0.01", "0.005"])
        self.assertEqual(rows[0], ["flume", "0.02", "1", "gauge G1 RMSE vs measured", "0.012 m",
                                   "2.0", "—"])
        self.assertEqual(rows[2][3], "**no summary.json (not postprocessed); no run.h5 (not "
                                     "solved)**<br>no error metric")
        self.assertNotIn("basin", text)  # not a run of the batch

    def test_readmes_without_markers_or_runs_are_untouched(self):
        self.assertEqual(self.readme("unrun_case"), self.readme_text["unrun_case"])
        self.assertEqual(self.readme("cavity"), self.readme_text["cavity"])

    def test_machine_and_commit(self):
        self.assertRegex(self.md, r"\*\*Machine:\*\* .+, \d+ (cores|CPUs)")
        self.assertIn("**Git commit:**", self.md)

    def test_plot(self):
        png = os.path.join(self.out, "plots", "flume.png")
        self.assertIn("![flume: error against wall time](plots/flume.png)", self.md)
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(os.path.join(self.out, "plots", "flume.dat")) as f:
            points = [l.split() for l in f if l.strip() and not l.startswith("#")]
        self.assertEqual(points, [["2", "0.012", "0.02"], ["16", "0.006", "0.01"]])
        # the cavity error is plotted, its Reynolds number is not
        with open(os.path.join(self.out, "plots", "cavity.dat")) as f:
            text = f.read()
        self.assertIn("u_rmse_vs_ghia", text)
        self.assertNotIn("cavity Re", text)

    def test_rerun_is_identical(self):
        subprocess.run(self.cmd, check=True, capture_output=True)
        with open(os.path.join(self.out, "validation.md")) as f:
            self.assertEqual(f.read(), self.md)
        self.assertEqual(sorted(os.listdir(self.out)), ["plots", "validation.md"])


if __name__ == "__main__":
    unittest.main()
