#!/usr/bin/env bash
# The validation batch on a Slurm cluster (`make cases SCHEDULER=slurm`): the runs that
# scripts/run_cases.sh plans (its --plan), one task of one job array each
# (scripts/slurm_case_job.sh: checkpoint on SIGTERM before the time limit, requeue, continue), and
# `make report` as a job that waits for the whole array (afterany).
#   scripts/slurm_cases.sh [--partition P] [--time T] [--cpus N] BIN TEND CASE...
#   scripts/slurm_cases.sh --status BIN TEND CASE...   each run's state (run.h5) and squeue
# The plan and the job ids go to runs/batch-logs/ (slurm-plan.txt, slurm-jobs.txt), each task's
# output to runs/batch-logs/slurm-<array>_<task>.log. Needs runs/, the build and this tree on a
# file system every node shares (docs/cluster.md).
set -euo pipefail
usage="usage: scripts/slurm_cases.sh [--status | --partition P --time T --cpus N] BIN TEND CASE..."
partition='' time_limit='' cpus=1 status_only=false
while [ $# -gt 0 ]; do
  case $1 in
    --partition) partition=$2; shift 2 ;;
    --time) time_limit=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --status) status_only=true; shift ;;
    -h | --help) echo "$usage"; exit 0 ;;
    --*) echo "$usage" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 2 ] || { echo "$usage" >&2; exit 2; }
[[ $cpus =~ ^[1-9][0-9]*$ ]] || { echo "slurm_cases: --cpus $cpus: expected a whole number" >&2; exit 2; }
bin=$1
tend=$2
shift 2
logs=runs/batch-logs
plan=$(bash scripts/run_cases.sh --plan "$bin" "$tend" "$@")
[ -n "$plan" ] || { echo "slurm_cases: no runs planned" >&2; exit 1; }

folder_of() {  # folder_of NAME DX TEND TAG (plan fields, "-" for empty)
  bash scripts/run_case.sh --folder "$1" "$2" "$3" "$bin" "$4"
}

if $status_only; then
  folders=()
  while read -r -a f; do folders+=("$(folder_of "${f[@]:0:4}")"); done <<< "$plan"
  PYTHONPATH=python${PYTHONPATH:+:$PYTHONPATH} /usr/bin/python3 - "${folders[@]}" <<'PY'
import os, sys
import bfsph
for folder in sys.argv[1:]:
    if not os.path.exists(os.path.join(folder, "run.h5")):
        state = "not started" if not os.path.exists(folder) else "preprocessed, not solved yet"
        print(f"{folder}: {state}")
        continue
    run = bfsph.Run(folder)
    try:
        attrs = run.attributes
        starts = len(run.monitors.get("processes", {}).get("start_step", []))
    except Exception as error:  # a run.h5 the solver is writing
        print(f"{folder}: running ({error.__class__.__name__} reading run.h5)")
        continue
    steps = attrs.get("steps", "?")
    done = " postprocessed" if os.path.exists(os.path.join(folder, "summary.json")) else ""
    print(f"{folder}: {run.status}, {steps} steps, {starts} solver start(s){done}")
PY
  if command -v squeue >/dev/null && [ -f "$logs/slurm-jobs.txt" ]; then
    ids=$(awk '{print $2}' "$logs/slurm-jobs.txt" | paste -sd,)
    echo "squeue (jobs $ids):"
    squeue -j "$ids" -o '%.18i %.12j %.9T %.10M %.10l %R' || echo "  (squeue failed: jobs long gone, or SLURM_CONF not set?)"
  fi
  exit 0
fi

command -v sbatch >/dev/null || { echo "slurm_cases: no sbatch: not on a Slurm submit host" >&2; exit 1; }
mkdir -p "$logs"
printf '%s\n' "$plan" > "$logs/slurm-plan.txt"
n=$(wc -l < "$logs/slurm-plan.txt")
opts=(--parsable --chdir="$PWD" --cpus-per-task="$cpus")
[ -n "$partition" ] && opts+=(--partition="$partition")
[ -n "$time_limit" ] && opts+=(--time="$time_limit")
array=$(sbatch "${opts[@]}" --job-name=bfsph-cases --array="0-$((n - 1))" \
  --output="$logs/slurm-%A_%a.log" scripts/slurm_case_job.sh "$logs/slurm-plan.txt" "$bin")
array=${array%%;*}
report=$(sbatch "${opts[@]}" --cpus-per-task=1 --job-name=bfsph-report \
  --dependency="afterany:$array" --output="$logs/slurm-report-%j.log" --wrap="make report")
report=${report%%;*}
printf 'array %s\nreport %s\n' "$array" "$report" > "$logs/slurm-jobs.txt"
echo "slurm_cases: $n runs in job array $array (output in $logs/slurm-${array}_<task>.log); make report in job $report after them"
echo "slurm_cases: make cases-status SCHEDULER=slurm shows where they stand"
