#!/usr/bin/env bash
# Runs the three stages of one case into runs/<case>-<dx>[-t<end>][-<tag>]/, skipping a stage
# whose inputs are older than its outputs (so `make case` twice does nothing the second time).
#   scripts/run_case.sh NAME [DX] [TEND] [BIN] [TAG] [KEY=VALUE ...]
#   scripts/run_case.sh --folder NAME [DX] [TEND] [BIN] [TAG]   prints the run folder, runs nothing
# "-" for DX, TEND or TAG is the same as leaving it empty (the case's own value, no tag), as in a
# plan line of scripts/run_cases.sh.
# KEY=VALUE pairs are --set options of the preprocessor (a TAG names the folder they go to); an
# argument may hold several, separated by blanks, and quotes in them stay (TOML strings).
# PLOT_TIMES=t1,t2,... in the environment: the particle plots' times (bfsph-postprocess
# --plot-times), instead of the case's [[plot]] times.
# Exit status: 0 for a completed run (or one stopped by --max-steps); 3 for a run that failed
# (stopped by a guard or an error, now or when it was made; its outputs are postprocessed all the
# same); the solver's 128 + signal when it was interrupted (its checkpoint continues it, and
# nothing is postprocessed); else the failing stage's.
set -euo pipefail
folder_only=false
if [ "${1:-}" = --folder ]; then
  folder_only=true
  shift
fi
name=$1
dx=${2:-}
tend=${3:-}
[ "$dx" = - ] && dx=
[ "$tend" = - ] && tend=
bin=${4:-build/bin}
tag=${5:-}
[ "$tag" = - ] && tag=
shift $(( $# < 5 ? $# : 5 ))
case_dir=geometries/$name
[ -f "$case_dir/case.toml" ] || { echo "run_case: no case $case_dir/case.toml" >&2; exit 1; }
if [ -z "$dx" ]; then
  dx=$(sed -n 's/^dx *= *\([0-9.eE+-]*\).*/\1/p' "$case_dir/case.toml" | head -1)
fi
out=runs/$name-$dx${tend:+-t$tend}${tag:+-$tag}
if $folder_only; then
  echo "$out"
  exit 0
fi
sets=(--set "particles.dx=$dx")
[ -n "$tend" ] && sets+=(--set "time.end=$tend")
for arg in "$@"; do
  read -r -a kvs <<< "$arg" || true
  for kv in "${kvs[@]}"; do sets+=(--set "$kv"); done
done

# The settings a folder was made with (.run_case.sets, one --set per line): a run of other settings
# in the same folder kept the old results, since no input file of the case had changed.
base_sets=2
[ -n "$tend" ] && base_sets=4
if ((${#sets[@]} > base_sets)) && [ -z "$tag" ]; then
  echo "run_case: SET without TAG: the run would share $out with the case's own settings;" \
    "name its folder with TAG=<word>" >&2
  exit 2
fi
sets_file=$out/.run_case.sets
wanted=$(printf '%s\n' "${sets[@]}")
# (A folder made before the settings were recorded is taken as it is.)
if [ -f "$out/case.h5" ] && [ -f "$sets_file" ]; then
  made=$(cat "$sets_file")
  if [ "$made" != "$wanted" ]; then
    echo "run_case: $out was made with $(echo $made | sed 's/--set //g'), not" \
      "$(echo $wanted | sed 's/--set //g'): give these settings another TAG=, or remove $out" >&2
    exit 2
  fi
fi

newer() {  # newer TARGET SOURCES...: true if TARGET is missing or older than any source
  local target=$1; shift
  [ -e "$target" ] || return 0
  [ -n "$(find "$@" -newer "$target" -print -quit 2>/dev/null)" ]
}

if newer "$out/case.h5" "$case_dir" "$bin/bfsph-preprocess"; then
  report=$("$bin/bfsph-preprocess" "$case_dir/case.toml" "${sets[@]}" -o "$out")
  printf '%s\n' "$report"
  printf '%s\n' "$wanted" > "$sets_file"
  # Only what the postprocess reads changed ([[gauge]], [[probe]], [[plot]], ...): the run holds,
  # and its run.h5 is as new as the case again, so the postprocess alone runs.
  if [[ $report == *"kept the results of the run"* ]] && [ -f "$out/run.h5" ]; then
    touch -r "$out/case.h5" "$out/run.h5"
  fi
fi
# The run's status; "killed" for a run.h5 without one (the solver writes it at the end: a run
# killed with SIGKILL, or by a machine that went down).
run_status() {
  /usr/bin/python3 -c "import h5py, sys; s = h5py.File(sys.argv[1]).attrs.get('status', 'killed'); print(s.decode() if isinstance(s, bytes) else s)" "$out/run.h5" 2>/dev/null || true
}
status=$(run_status)
# A finished run (completed, or failed: the same inputs fail the same way) is kept; an interrupted
# or killed one (SIGTERM, --max-steps, SIGKILL) continues from its checkpoint; anything else is
# solved afresh.
stale=false
newer "$out/run.h5" "$out/case.h5" "$bin/bfsph-solve" && stale=true
solve=("$bin/bfsph-solve" "$out")
case "$status" in
  completed | failed*) $stale || solve=() ;;
  interrupted | "stopped after --max-steps" | killed)
    if ! $stale && [ -f "$out/checkpoint.h5" ]; then solve+=(--restart); else stale=true; fi ;;
  *) stale=true ;;
esac
# A stop (Ctrl-C, or the batch's SIGTERM to this run's process group) reaches the solver too,
# which writes its checkpoint; this script waits for that and then exits with its status.
trap 'echo "run_case: stopping $out" >&2' INT TERM
if [ ${#solve[@]} -gt 0 ]; then
  $stale && rm -rf "$out/snapshots" "$out/run.h5" "$out/checkpoint.h5"
  solve_status=0
  "${solve[@]}" || solve_status=$?
  if ((solve_status >= 128)); then
    echo "run_case: the solve of $out was interrupted; the same command continues it" >&2
    exit "$solve_status"
  fi
  if ((solve_status != 0)); then
    echo "run_case: the solve of $out stopped early; postprocessing what exists" >&2
  fi
fi
"$bin/bfsph-postprocess" "$out" ${PLOT_TIMES:+--plot-times "$PLOT_TIMES"}
echo "run_case: $out/particles.pvd (ParaView), $out/plots/, $out/summary.json"
case "$(run_status)" in
  failed*) exit 3 ;;
esac
