#!/usr/bin/env bash
# `make test-slurm` (opt-in, needs root): the batch path end to end on a single-node Slurm on this
# machine. Starts the cluster (scripts/slurm_cluster.sh), runs three short dam breaks of
# dam_break_flat through `scripts/slurm_cases.sh` (one job array, one CPU a task), stops one of them
# mid-solve as a time limit would (SIGTERM to its batch shell), and checks that
#   - the stopped task was requeued and its solve continued from its checkpoint (run.h5
#     /monitors/processes has two records) to completion;
#   - the report job ran after the array, and its rows (case, dx, end, particles, steps, status,
#     errors) equal those of the same three runs made locally by scripts/run_cases.sh (one thread);
# then stops the cluster (also on failure) and checks that no daemon is left.
#   scripts/test_slurm.sh BIN
# The two batches run in copies of the case and scripts under BFSPH_TEST_SLURM_DIR (default
# build/test-slurm), not in runs/; the cluster keeps its state in BFSPH_SLURM_STATE (as
# scripts/slurm_cluster.sh).
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: scripts/test_slurm.sh BIN" >&2; exit 2; }
bin=$(realpath "$1")
root=$PWD
work=${BFSPH_TEST_SLURM_DIR:-$root/build/test-slurm}

cluster="bash $root/scripts/slurm_cluster.sh"
fail() { echo "test_slurm: FAIL: $*" >&2; exit 1; }
say() { echo "test_slurm: $*"; }

rm -rf "$work/local" "$work/slurm"
for side in local slurm; do
  mkdir -p "$work/$side/geometries"
  cp -r Makefile scripts python "$work/$side/"
  cp -r geometries/dam_break_flat "$work/$side/geometries/"
  # Three short runs: a few seconds, about fifteen and about thirty on one core.
  printf '%s\n' "0.0073 0.4 -" "0.00365 0.2 -" "0.00365 0.4 -" \
    > "$work/$side/geometries/dam_break_flat/validation.runs"
done

cleanup() {
  $cluster stop || true
  local left
  left=$($cluster running | tr '\n' ' ' || true)
  [ -z "$left" ] || echo "test_slurm: FAIL: still running: $left" >&2
}
trap cleanup EXIT
$cluster start
eval "$($cluster env)"

# The batch on Slurm.
cd "$work/slurm"
bash scripts/slurm_cases.sh --cpus 1 "$bin" "" dam_break_flat
array=$(awk '$1 == "array" {print $2}' runs/batch-logs/slurm-jobs.txt)
report=$(awk '$1 == "report" {print $2}' runs/batch-logs/slurm-jobs.txt)
victim_task=2
victim=runs/dam_break_flat-0.00365-t0.4
# Stop the victim a few seconds into its solve (once run.h5 exists), as a time limit would.
for i in $(seq 300); do
  [ -f "$victim/run.h5" ] && [ "$(squeue -h -j "${array}_$victim_task" -o %T 2>/dev/null)" = RUNNING ] && break
  sleep 1
done
[ -f "$victim/run.h5" ] || fail "the solve of $victim did not start"
sleep 8
say "stopping task ${array}_$victim_task mid-solve (SIGTERM to its batch shell)"
scancel --signal=TERM --batch "${array}_$victim_task"
# Wait for everything, the report last.
for i in $(seq 900); do
  [ -z "$(squeue -h -j "$array,$report" -o %i 2>/dev/null)" ] && break
  sleep 2
done
[ -z "$(squeue -h -j "$array,$report" -o %i 2>/dev/null)" ] || fail "the jobs did not finish in 30 minutes"
bash scripts/slurm_cases.sh --status "$bin" "" dam_break_flat
grep -q "requeueing" "runs/batch-logs/slurm-${array}_$victim_task.log" \
  || fail "task ${array}_$victim_task was not stopped and requeued (runs/batch-logs/slurm-${array}_$victim_task.log)"
PYTHONPATH=python /usr/bin/python3 - runs/dam_break_flat-0.0073-t0.4 runs/dam_break_flat-0.00365-t0.2 "$victim" <<'PY' || fail "run states"
import sys
import bfsph
for folder in sys.argv[1:]:
    run = bfsph.Run(folder)
    starts = len(run.monitors["processes"]["start_step"])
    want = 2 if folder == sys.argv[-1] else 1
    print(f"test_slurm: {folder}: {run.status}, {starts} solver start(s) (expected completed, {want})")
    assert run.status == "completed" and starts == want
PY
[ -f reports/validation.md ] || fail "the report job wrote no reports/validation.md"

# The same runs locally.
cd "$work/local"
say "the same runs locally (one thread)"
OMP_NUM_THREADS=1 bash scripts/run_cases.sh "$bin" "" dam_break_flat > runs.log 2>&1 || fail "local batch (runs.log)"
make -s report > /dev/null

rows() {  # the report's run rows without wall time, threads, throughput, PPE share and the note
  # on a restarted run's wall time (the row of the run stopped on Slurm has it)
  awk -F'|' '/^\| dam_break_flat /{print $2 "|" $3 "|" $4 "|" $5 "|" $6 "|" $11 "|" $12 "|" $13}' "$1" |
    sed 's/<br>restarted from a checkpoint: [^|]*|/ |/'
}
rows "$work/local/reports/validation.md" > "$work/local.rows"
rows "$work/slurm/reports/validation.md" > "$work/slurm.rows"
[ "$(wc -l < "$work/local.rows")" -eq 3 ] || fail "expected 3 rows in the local report"
diff "$work/local.rows" "$work/slurm.rows" || fail "the Slurm batch's report rows differ from the local batch's"
say "PASS: 3 runs on Slurm, one stopped and continued from its checkpoint; report rows equal the local batch's"
