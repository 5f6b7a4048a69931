#!/usr/bin/python3
"""scripts/hard_cases.py (make hard-cases) on real runs of the commands: a short dam break held to
a loose guard completes and its row reports the energy and particles; the same run held to a
guard it cannot meet stops, and its row names the guard that stopped it.
Usage: test_hard_cases.py BFSPH_PREPROCESS BFSPH_SOLVE BFSPH_POSTPROCESS"""
import os, re, subprocess, sys, tempfile, unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
SCRIPT = os.path.join(ROOT, "scripts", "hard_cases.py")
CASE = os.path.join(ROOT, "geometries", "dam_break_flat", "case.toml")
BIN = {}


def run_stages(out, *sets):
    args = [BIN["pre"], CASE, "-o", out, "--set", "particles.dx=0.0073", "--set",
            "time.output_interval=0.01"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    solve = subprocess.run([BIN["solve"], out, "--quiet", "--threads", "1"], capture_output=True,
                           text=True)
    subprocess.run([BIN["post"], out], check=True, capture_output=True)
    return solve


class HardCasesTest(unittest.TestCase):
    def test_rows(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = os.path.join(tmp, "runs")
            ok = run_stages(os.path.join(runs, "dam_break_flat-0.0073-t0.05"), "time.end=0.05")
            self.assertEqual(ok.returncode, 0, ok.stderr)
            # The L/dx = 20 collapse gains 1 % by t = 0.13 s (reports/robustness.md): held to
            # 0.5 %, it stops on the guard before 0.2 s.
            stopped = run_stages(os.path.join(runs, "dam_break_flat-0.0073-t0.2"),
                                 "time.end=0.2", "guard.energy_gain=0.005")
            self.assertNotEqual(stopped.returncode, 0)
            self.assertIn("guard.energy_gain", stopped.stderr)
            r = subprocess.run([sys.executable, SCRIPT, "--runs", runs, "--out", tmp,
                                "dam_break_flat", "lee_wet_dry"], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "hard_cases.md")) as f:
                rows = {l.split("|")[1].strip(): l for l in f if l.startswith("| `")}
            done = rows["`dam_break_flat-0.0073-t0.05`"]
            self.assertIn("| completed |", done)
            self.assertIn("**meets the targets**", done)
            self.assertIn("0.05 of 0.05 s", done)
            self.assertIn("800 → 800", done)
            # energy: the collapse's first 0.05 s lose a little (−0.15 %), they do not gain
            gain = float(re.search(r"\| ([+-][0-9.]+) % \(stop at \+20.00 %\)", done).group(1))
            self.assertLess(gain, 0.5)
            halted = rows["`dam_break_flat-0.0073-t0.2`"]
            self.assertIn("energy rose", halted)
            self.assertIn("stopped with its cause", halted)
            self.assertIn("stop at +0.50 %", halted)
            self.assertIn("| `lee_wet_dry` | – | – | not run |", rows["`lee_wet_dry`"])


if __name__ == "__main__":
    BIN.update(pre=sys.argv[1], solve=sys.argv[2], post=sys.argv[3])
    del sys.argv[1:4]
    unittest.main()
