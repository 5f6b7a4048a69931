#!/usr/bin/env bash
# The validation batch: for every case, the runs listed in geometries/<case>/validation.runs
# (one per line: DX TEND TAG KEY=VALUE ..., "-" for the case's own value or no tag; # comments),
# or the case at its own dx when it has no such file. TEND on the command line overrides every
# line's end time (a short smoke pass of the whole batch).
#   [RUNS=N] scripts/run_cases.sh BIN TEND CASE...
#   scripts/run_cases.sh --plan BIN TEND CASE...   prints the runs, one a line (NAME DX TEND TAG
#                                                  [KEY=VALUE ...], "-" for empty), runs nothing
# Every list is read before anything runs, so a bad line (or two lines for one run folder) stops
# the batch before it starts. RUNS (default 1) runs that many at once, each on one thread unless
# OMP_NUM_THREADS says otherwise, with its output in runs/batch-logs/<folder>.log; on 2 cores
# RUNS=2 halves the batch. A run that fails does not stop the others; the batch then exits 1
# naming them. Ctrl-C or SIGTERM stops the batch: the running solves write their checkpoints
# (the same command continues them) and nothing new starts.
set -euo pipefail
plan_only=false
if [ "${1:-}" = --plan ]; then
  plan_only=true
  shift
fi
if [ $# -lt 2 ]; then
  echo "usage: scripts/run_cases.sh [--plan] BIN TEND CASE..." >&2
  exit 2
fi
bin=$1
tend_override=$2
shift 2
parallel=${RUNS:-1}
if ! [[ $parallel =~ ^[1-9][0-9]*$ ]]; then
  echo "run_cases: RUNS=$parallel: expected a whole number of runs at once, at least 1" >&2
  exit 1
fi

# One entry per run: NAME DX TEND TAG [KEY=VALUE ...], "-" for an empty field.
planned=()
declare -A line_of=()  # run folder -> the line that asked for it
plan() {  # plan WHERE NAME DX TEND TAG [KEY=VALUE ...]
  local where=$1 out
  shift
  local f=("$@")
  out=$(bash scripts/run_case.sh --folder "${f[0]}" "${f[1]}" "${f[2]}" "$bin" "${f[3]}")
  if [ -n "${line_of[$out]:-}" ]; then
    echo "run_cases: $where: the same run folder $out as ${line_of[$out]}" >&2
    exit 1
  fi
  line_of[$out]=$where
  planned+=("$*")
}
for c in "$@"; do
  list=geometries/$c/validation.runs
  if [ ! -f "$list" ]; then
    plan "case $c" "$c" - "${tend_override:--}" -
    continue
  fi
  line_no=0
  while IFS= read -r line || [ -n "$line" ]; do
    line_no=$((line_no + 1))
    line=${line%%#*}
    read -r -a f <<< "$line" || true
    [ ${#f[@]} -eq 0 ] && continue
    if [ ${#f[@]} -lt 3 ]; then
      echo "run_cases: $list:$line_no: expected DX TEND TAG [KEY=VALUE ...], got '$line'" >&2
      exit 1
    fi
    [ -n "$tend_override" ] && f[1]=$tend_override
    plan "$list:$line_no" "$c" "${f[@]}"
  done < "$list"
done

if $plan_only; then
  ((${#planned[@]} == 0)) || printf '%s\n' "${planned[@]}"
  exit 0
fi

if ((parallel > 1)); then
  export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
  mkdir -p runs/batch-logs
fi
# Each run in a process group of its own (job control), so that stopping the batch reaches the
# run's stages, and a terminal's Ctrl-C reaches the batch rather than each run on its own.
set -m
failed=()
declare -A label_of=()  # pid -> the run it is, for every run started and not yet waited for
running=0               # (counted apart: set -u takes an empty associative array for unset)
stop() {
  trap - INT TERM
  echo "run_cases: stopping: the running solves write their checkpoints; the same command" \
    "continues them" >&2
  if ((running > 0)); then
    for pid in "${!label_of[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || true; done
  fi
  wait || true
  exit 130
}
trap stop INT TERM
reap() {  # waits for one run to end and notes whether it failed
  local pid= status=0
  wait -n -p pid "${!label_of[@]}" || status=$?
  [ -n "$pid" ] || return 0  # a signal interrupted the wait: stop() takes over
  ((status == 0)) || failed+=("${label_of[$pid]}")
  unset "label_of[$pid]"
  running=$((running - 1))
}
for entry in "${planned[@]}"; do
  read -r -a f <<< "$entry"
  for k in 1 2 3; do [ "${f[$k]}" = - ] && f[$k]=; done
  args=("${f[0]}" "${f[1]}" "${f[2]}" "$bin" "${f[3]}" "${f[@]:4}")
  label="${f[0]} ${f[1]:-(its dx)}${f[2]:+ to ${f[2]} s}${f[3]:+ [${f[3]}]}"
  while ((running >= parallel)); do reap; done
  if ((parallel == 1)); then
    bash scripts/run_case.sh "${args[@]}" </dev/null &
  else
    out=$(bash scripts/run_case.sh --folder "${args[@]:0:5}")
    log=runs/batch-logs/$(basename "$out").log
    bash scripts/run_case.sh "${args[@]}" </dev/null >"$log" 2>&1 &
    echo "run_cases: started $label (output in $log)"
  fi
  label_of[$!]=$label
  running=$((running + 1))
done
while ((running > 0)); do reap; done

if ((${#failed[@]} > 0)); then
  printf 'run_cases: failed: %s\n' "${failed[@]}" >&2
  exit 1
fi
