#!/usr/bin/python3
"""scripts/run_cases.sh (make cases): every line of a case's validation.runs becomes a run folder
through the real three stages, a tag carries its --set settings into its own folder, a case
without the file runs once at its own dx, a second pass redoes nothing, and a bad line names the
file and line. Usage: test_run_cases.py BIN_DIR (holding bfsph-preprocess, -solve, -postprocess)"""
import os, shutil, subprocess, sys, tempfile, time, unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
BIN = None  # set from argv


class RunCasesTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        os.symlink(os.path.join(ROOT, "scripts"), os.path.join(self.dir, "scripts"))
        geo = os.path.join(self.dir, "geometries")
        os.mkdir(geo)
        for case in ("dam_break_flat", "still_water_bump"):
            shutil.copytree(os.path.join(ROOT, "geometries", case), os.path.join(geo, case))
        with open(os.path.join(geo, "dam_break_flat", "validation.runs"), "w") as f:
            f.write("# DX TEND TAG KEY=VALUE ...\n"
                    "0.0146  0.01  -\n"
                    "\n"
                    "-       0.01  coef  shifting.coefficient=1.5 physics.wall=\"no_slip\""
                    "  # a comment\n")
        os.remove(os.path.join(geo, "still_water_bump", "validation.runs"))

    def tearDown(self):
        self.tmp.cleanup()

    def run_cases(self, tend, *cases, runs="1"):
        # One thread per solve: ctest runs tests side by side on a 2-core machine.
        env = dict(os.environ, OMP_NUM_THREADS="1", RUNS=runs)
        return subprocess.run(["bash", "scripts/run_cases.sh", BIN, tend, *cases], cwd=self.dir,
                              capture_output=True, text=True, env=env)

    def test_every_listed_run_gets_its_folder(self):
        r = self.run_cases("", "dam_break_flat")
        self.assertEqual(r.returncode, 0, r.stderr)
        runs = os.path.join(self.dir, "runs")
        plain = os.path.join(runs, "dam_break_flat-0.0146-t0.01")
        # "-" for DX: the case's own dx (0.00365); the tag names a folder of its own.
        tagged = os.path.join(runs, "dam_break_flat-0.00365-t0.01-coef")
        self.assertEqual(sorted(os.listdir(runs)), sorted([os.path.basename(plain),
                                                           os.path.basename(tagged)]))
        for out in (plain, tagged):
            self.assertTrue(os.path.isfile(os.path.join(out, "summary.json")), out)
        with open(os.path.join(tagged, "case.resolved.toml")) as f:
            resolved = f.read()
        self.assertIn("coefficient = 1.5", resolved)
        self.assertIn('wall = "no_slip"', resolved)  # a TOML string keeps its quotes
        self.assertIn("dx = 0.00365", resolved)
        again = self.run_cases("", "dam_break_flat")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertNotIn("PPE", again.stderr)  # no progress line: nothing solved again

    def test_an_interrupted_run_continues_from_its_checkpoint(self):
        r = self.run_cases("0.02", "still_water_bump")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(self.dir, "runs", "still_water_bump-0.02-t0.02")
        # Stop it half-way, as SIGTERM would, and run the batch again.
        shutil.rmtree(out)
        pre = subprocess.run([os.path.join(BIN, "bfsph-preprocess"),
                              "geometries/still_water_bump/case.toml", "-o", out,
                              "--set", "particles.dx=0.02", "--set", "time.end=0.02"],
                             cwd=self.dir, capture_output=True, text=True)
        self.assertEqual(pre.returncode, 0, pre.stderr)
        half = subprocess.run([os.path.join(BIN, "bfsph-solve"), out, "--max-steps", "3",
                               "--quiet"], cwd=self.dir, capture_output=True, text=True)
        self.assertEqual(half.returncode, 0, half.stderr)
        again = self.run_cases("0.02", "still_water_bump")
        self.assertEqual(again.returncode, 0, again.stderr)
        run = self.run_h5(out)
        self.assertEqual(run["status"], "completed")
        self.assertAlmostEqual(run["end_time"], 0.02)
        # The first process's 3 steps, then a restart (from the checkpoint's step: with a kept
        # multigrid hierarchy an earlier one).
        self.assertEqual(run["steps"][0], 3)
        self.assertEqual(len(run["steps"]), 2)

    def test_a_killed_run_continues_from_its_checkpoint(self):
        out = os.path.join(self.dir, "runs", "still_water_bump-0.02-t0.5")
        pre = subprocess.run([os.path.join(BIN, "bfsph-preprocess"),
                              "geometries/still_water_bump/case.toml", "-o", out,
                              "--set", "particles.dx=0.02", "--set", "time.end=0.5",
                              "--set", "time.checkpoint_interval=0"],
                             cwd=self.dir, capture_output=True, text=True)
        self.assertEqual(pre.returncode, 0, pre.stderr)
        # SIGKILL mid-run: run.h5 has no status, the last checkpoint is whole.
        solve = subprocess.Popen([os.path.join(BIN, "bfsph-solve"), out, "--quiet",
                                  "--threads", "1"], cwd=self.dir, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
        checkpoint = os.path.join(out, "checkpoint.h5")
        deadline = time.monotonic() + 120  # a loaded machine starts slowly
        while time.monotonic() < deadline:
            if os.path.exists(checkpoint) or solve.poll() is not None:
                break
            time.sleep(0.01)
        solve.kill()
        solve.wait()
        # Killed before it finished, with a checkpoint: what the rest of the test needs.
        self.assertEqual(solve.returncode, -9, "the solve ended before it could be killed")
        self.assertTrue(os.path.exists(checkpoint))
        started = self.run_h5(out)["started"]
        again = self.run_cases("0.5", "still_water_bump")
        self.assertEqual(again.returncode, 0, again.stderr)
        run = self.run_h5(out)
        self.assertEqual(run["status"], "completed")
        self.assertAlmostEqual(run["end_time"], 0.5)
        # Not solved afresh (that writes run.h5 anew); the killed process left no record.
        self.assertEqual(run["started"], started)
        self.assertEqual(len(run["start_step"]), 1)

    def test_override_and_a_case_without_a_list(self):
        r = self.run_cases("0.01", "still_water_bump")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(os.listdir(os.path.join(self.dir, "runs")), ["still_water_bump-0.02-t0.01"])

    def test_runs_side_by_side(self):
        r = self.run_cases("0.01", "dam_break_flat", "still_water_bump", runs="2")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        runs = os.path.join(self.dir, "runs")
        folders = ["dam_break_flat-0.0146-t0.01", "dam_break_flat-0.00365-t0.01-coef",
                   "still_water_bump-0.02-t0.01"]
        self.assertEqual(sorted(d for d in os.listdir(runs) if d != "batch-logs"), sorted(folders))
        for d in folders:
            self.assertTrue(os.path.isfile(os.path.join(runs, d, "summary.json")), d)
        logs = os.listdir(os.path.join(runs, "batch-logs"))
        self.assertEqual(sorted(logs), sorted(d + ".log" for d in folders))
        self.assertEqual(r.stdout.count("run_cases: started "), 3, r.stdout)

    def test_a_failed_run_does_not_stop_the_others(self):
        # A dx the preprocessor refuses: that run fails, the other one still gets its folder.
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "validation.runs"), "w") as f:
            f.write("-0.01  0.01  -\n0.0146  0.01  -\n")
        for runs in ("1", "2"):
            shutil.rmtree(os.path.join(self.dir, "runs"), ignore_errors=True)
            r = self.run_cases("", "dam_break_flat", runs=runs)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("run_cases: failed: dam_break_flat -0.01 to 0.01 s", r.stderr)
            self.assertTrue(os.path.isfile(os.path.join(
                self.dir, "runs", "dam_break_flat-0.0146-t0.01", "summary.json")), runs)

    def test_a_bad_line_or_runs_value_stops_the_batch_before_it_starts(self):
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "validation.runs"), "a") as f:
            f.write("0.0146 0.01\n")
        r = self.run_cases("0.001", "still_water_bump", "dam_break_flat")
        self.assertNotEqual(r.returncode, 0)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "runs")), "a run started")
        r = self.run_cases("0.001", "still_water_bump", runs="two")
        self.assertEqual(r.returncode, 1)
        self.assertIn("RUNS=two: expected a whole number", r.stderr)

    def test_a_guard_stop_is_listed_as_failed(self):
        # A blow-up guard that cannot be met: the run stops with its cause (exit 3).
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "validation.runs"), "w") as f:
            f.write("0.0146  0.05  tight  guard.speed_factor=0.05\n")
        r = self.run_cases("", "dam_break_flat")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("run_cases: failed: dam_break_flat 0.0146 to 0.05 s [tight]", r.stderr)
        out = os.path.join(self.dir, "runs", "dam_break_flat-0.0146-t0.05-tight")
        self.assertTrue(os.path.isfile(os.path.join(out, "summary.json")), "not postprocessed")

    def test_two_lines_for_one_folder_stop_the_batch_before_it_starts(self):
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "validation.runs"), "w") as f:
            f.write("0.00365  0.01  -\n-  0.01  -  shifting.coefficient=1.5\n")
        r = self.run_cases("", "dam_break_flat", runs="2")
        self.assertEqual(r.returncode, 1)
        self.assertIn("validation.runs:2: the same run folder runs/dam_break_flat-0.00365-t0.01 as "
                      "geometries/dam_break_flat/validation.runs:1", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "runs", "dam_break_flat-0.00365-t0.01")))

    def test_sigterm_stops_the_batch_and_its_runs_checkpoint(self):
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "validation.runs"), "w") as f:
            # Two runs of a few seconds each, stopped early in both; the third must not start.
            f.write("0.0073  0.4  -\n0.0073  0.4  b  shifting.coefficient=1.5\n0.0146  0.3  -\n")
        env = dict(os.environ, OMP_NUM_THREADS="1", RUNS="2")
        batch = subprocess.Popen(["bash", "scripts/run_cases.sh", BIN, "", "dam_break_flat"],
                                 cwd=self.dir, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True, env=env)
        runs = os.path.join(self.dir, "runs")
        started = ("dam_break_flat-0.0073-t0.4", "dam_break_flat-0.0073-t0.4-b")
        first = [os.path.join(runs, d, "snapshots", "snap_000002.h5") for d in started]
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not all(os.path.exists(p) for p in first):
            time.sleep(0.05)
        batch.terminate()
        _, err = batch.communicate(timeout=120)
        self.assertEqual(batch.returncode, 130, err)
        self.assertIn("run_cases: stopping", err)
        for d in started:
            status = self.run_h5(os.path.join(runs, d))["status"]
            if status == "completed":
                continue  # it finished before the signal (a fast machine)
            self.assertEqual(status, "interrupted")
            self.assertTrue(os.path.isfile(os.path.join(runs, d, "checkpoint.h5")), d)
        self.assertFalse(os.path.exists(os.path.join(runs, "dam_break_flat-0.0146-t0.3")),
                         "a run started after the signal")

    def test_a_bad_line_names_file_and_line(self):
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "validation.runs"), "a") as f:
            f.write("0.0146 0.01\n")
        r = self.run_cases("0.001", "dam_break_flat")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("geometries/dam_break_flat/validation.runs:5: expected DX TEND TAG", r.stderr)

    @staticmethod
    def run_h5(out):
        """run.h5's status and end time, and its processes' start steps."""
        import h5py
        with h5py.File(os.path.join(out, "run.h5"), "r") as f:
            a = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
            g = f["monitors/processes"] if "monitors/processes" in f else {}
            starts = list(g["start_step"][()]) if g else []
            steps = list(g["steps"][()]) if g else []
        return {"status": a.get("status"), "end_time": a.get("end_time"),
                "started": a.get("started"), "start_step": starts, "steps": steps}

    def run_case(self, tag, *sets):
        env = dict(os.environ, OMP_NUM_THREADS="1")
        return subprocess.run(["bash", "scripts/run_case.sh", "dam_break_flat", "0.0146", "0.01",
                               BIN, tag, *sets], cwd=self.dir, capture_output=True, text=True,
                              env=env)

    def test_other_settings_never_reuse_a_folder(self):
        # `make case SET='time.cfl=0.1'` without TAG reused the case's own run, silently.
        r = self.run_case("", "time.cfl=0.1")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("SET without TAG", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "runs")))
        self.assertEqual(self.run_case("cfl", "time.cfl=0.1").returncode, 0)
        again = self.run_case("cfl", "time.cfl=0.1")  # the same settings: nothing to do
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertNotIn("PPE", again.stderr)
        # The same TAG with other settings: refused, naming both.
        other = self.run_case("cfl", "time.cfl=0.2")
        self.assertEqual(other.returncode, 2, other.stderr)
        self.assertIn("dam_break_flat-0.0146-t0.01-cfl was made with particles.dx=0.0146 "
                      "time.end=0.01 time.cfl=0.1, not particles.dx=0.0146 time.end=0.01 "
                      "time.cfl=0.2", other.stderr)

    def test_a_probe_added_to_a_finished_run_needs_no_solve(self):
        self.assertEqual(self.run_case("p").returncode, 0)
        with open(os.path.join(self.dir, "geometries", "dam_break_flat", "case.toml"), "a") as f:
            f.write('\n[[probe]]\nname = "P1"\nx = 0.05\ny = 0.02\n')
        r = self.run_case("p")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("kept the results of the run", r.stdout)
        self.assertNotIn("PPE", r.stderr)  # no progress line: nothing solved again
        out = os.path.join(self.dir, "runs", "dam_break_flat-0.0146-t0.01-p")
        with open(os.path.join(out, "probes.csv")) as f:
            self.assertEqual(f.readline().strip(), "t_s,P1_u_m_s,P1_v_m_s,P1_p_pa")


if __name__ == "__main__":
    BIN = os.path.abspath(sys.argv.pop(1))
    unittest.main()
