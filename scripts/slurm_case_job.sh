#!/usr/bin/env bash
# One task of the Slurm job array that scripts/slurm_cases.sh submits: the run on line
# SLURM_ARRAY_TASK_ID + 1 of PLAN (scripts/run_cases.sh --plan's lines), through the three stages
# of scripts/run_case.sh, on the task's CPUs (OMP_NUM_THREADS = --cpus-per-task).
#   sbatch --array=0-<n-1> scripts/slurm_case_job.sh PLAN BIN
# Before the time limit (or on `scancel --signal=TERM --batch`) Slurm sends this shell SIGTERM
# (--signal=B:TERM@60); it passes it on to the run, whose solver writes its checkpoint and stops,
# and then requeues the task: started again, run_case.sh continues the solve from the checkpoint.
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --signal=B:TERM@60
set -euo pipefail
if [ $# -ne 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=0-<n-1> scripts/slurm_case_job.sh PLAN BIN" >&2
  exit 2
fi
plan=$1
bin=$2
line=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" "$plan")
[ -n "$line" ] || { echo "slurm_case_job: $plan has no line $((SLURM_ARRAY_TASK_ID + 1))" >&2; exit 2; }
read -r -a f <<< "$line"  # run_case.sh takes its "-" fields as empty
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
task=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}
echo "slurm_case_job: task $task (restart ${SLURM_RESTART_COUNT:-0}) on $(hostname) at" \
  "$(date -u +%FT%TZ): ${f[*]}, $OMP_NUM_THREADS threads"

# The run in a process group of its own, so that SIGTERM reaches its stages and the solver.
set -m
bash scripts/run_case.sh "${f[0]}" "${f[1]}" "${f[2]}" "$bin" "${f[3]}" "${f[@]:4}" </dev/null &
pid=$!
stopping=false
trap 'stopping=true; echo "slurm_case_job: SIGTERM: checkpointing $task" >&2; kill -TERM -- "-$pid" 2>/dev/null || true' TERM
status=0
wait "$pid" || status=$?
if $stopping; then  # the trap interrupted the wait: wait for the run's own end
  status=0
  wait "$pid" || status=$?
fi
if ((status >= 128)); then
  echo "slurm_case_job: $task stopped (status $status) with its checkpoint written; requeueing it" >&2
  scontrol requeue "$task"
  exit 0
fi
exit "$status"
