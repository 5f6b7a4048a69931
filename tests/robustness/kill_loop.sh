#!/usr/bin/env bash
# SIGKILL loop: a run killed at random moments and restarted from its checkpoint each time must end
# bit-identical to an uninterrupted one, and no kill may leave a truncated .h5 file behind. SIGKILL
# cannot be caught, so this tests what the solver does *before* a kill (atomic renames, checkpoint
# and snapshots in step), not its signal handling (the SIGTERM test covers that).
#
# usage: kill_loop.sh BIN_DIR GEOMETRIES_DIR [KILLS]   (KILL_LOOP_SEED=n repeats a sequence)
set -euo pipefail

bin=$1
geometries=$2
kills=${3:-6}
here=$(cd "$(dirname "$0")" && pwd)
check="/usr/bin/python3 $here/h5_check.py"
seed=${KILL_LOOP_SEED:-$$}
RANDOM=$seed
fail_context="seed $seed"
source "$here/common.sh" kill_loop

# A short dam break, coarse; a checkpoint after every step (checkpoint_interval is wall-clock
# seconds, 0 = always), so kills land before, during and after checkpoint and snapshot writes.
dam_break "$work/ref" 0.06 --set time.checkpoint_interval=0
cp -r "$work/ref" "$work/run"

start_ns=$(date +%s%N)
"$bin/bfsph-solve" "$work/ref" --threads 1 --quiet >"$work/ref.log" 2>&1 ||
  fail "reference run: $(cat "$work/ref.log")"
ref_ms=$((($(date +%s%N) - start_ns) / 1000000))

# Kill at a random moment of the (remaining) run: up to 60 % of the reference's wall time, so most
# launches die mid-run; a launch that finishes first simply ends the loop early.
killed=0 launches=0 completed=0
while ((killed < kills && launches < 4 * kills)); do
  args=(--threads 1 --quiet)
  [[ -f $work/run/checkpoint.h5 ]] && args+=(--restart)
  launches=$((launches + 1))
  "$bin/bfsph-solve" "$work/run" "${args[@]}" >>"$work/run.log" 2>&1 &
  pid=$!
  delay_ms=$((50 + RANDOM % (ref_ms * 6 / 10 + 1)))
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -KILL "$pid" 2>/dev/null || true
  status=0
  { wait "$pid"; } 2>/dev/null || status=$?
  if ((status == 137)); then
    killed=$((killed + 1))
    echo "kill $killed: after ${delay_ms} ms (${args[*]})"
  elif ((status == 0)); then
    echo "launch $launches (${args[*]}) completed before its kill after ${delay_ms} ms"
    completed=1
    break
  else
    fail "launch $launches (${args[*]}) exited with $status: $(tail -5 "$work/run.log")"
  fi
done
if ((!completed)); then
  args=(--threads 1 --quiet)
  [[ -f $work/run/checkpoint.h5 ]] && args+=(--restart)
  "$bin/bfsph-solve" "$work/run" "${args[@]}" >>"$work/run.log" 2>&1 ||
    fail "final launch (${args[*]}): $(tail -5 "$work/run.log")"
fi
((killed >= 1)) || fail "no launch was killed mid-run (reference took ${ref_ms} ms)"

# Every snapshot, and the final state, as the uninterrupted run has them.
ref_snaps=("$work"/ref/snapshots/snap_*.h5)
run_snaps=("$work"/run/snapshots/snap_*.h5)
((${#ref_snaps[@]} == 7)) || fail "reference has ${#ref_snaps[@]} snapshots, expected 7"
((${#run_snaps[@]} == ${#ref_snaps[@]})) ||
  fail "killed run has ${#run_snaps[@]} snapshots, reference ${#ref_snaps[@]}"
for s in "${ref_snaps[@]}"; do
  $check same "$s" "$work/run/snapshots/$(basename "$s")" || fail "$(basename "$s") differs"
done
$check same "$work/ref/checkpoint.h5" "$work/run/checkpoint.h5" --ignore-attr written ||
  fail "final checkpoint differs"
# The per-step history too: each restart takes it from its checkpoint, so run.h5 ends with every
# step, not only those after the last kill.
$check same "$work/ref/run.h5" "$work/run/run.h5" --only log || fail "run.h5 /log differs"
# The per-step monitors too (the per-process records differ by design: one run had several).
for monitor in energy devices; do
  $check same "$work/ref/run.h5" "$work/run/run.h5" --only "monitors/$monitor" ||
    fail "run.h5 /monitors/$monitor differs"
done
$check same "$work/ref/run.h5" "$work/run/run.h5" --only bottom || fail "run.h5 /bottom differs"
status_text=$(/usr/bin/python3 -c 'import h5py, sys; s = h5py.File(sys.argv[1])["/"].attrs["status"]
print(s.decode() if isinstance(s, bytes) else s)' "$work/run/run.h5")
[[ $status_text == completed ]] || fail "run.h5 status is '$status_text'"
$check readable "$work/run" || fail "a .h5 file in OUT does not read"
leftovers=$(find "$work/run" -name '.*.tmp*' | wc -l)
((leftovers == 0)) || fail "$leftovers temporary files left: $(find "$work/run" -name '.*.tmp*')"

echo "kill_loop: PASS (seed $seed): $killed kills in $launches launches, reference ${ref_ms} ms," \
  "${#ref_snaps[@]} snapshots, the final checkpoint and the run.h5 log bit-identical"
