#!/usr/bin/env bash
# Postprocessing a run that is still being written: bfsph-postprocess, run again and again next to
# a live bfsph-solve, must work on the snapshots that exist at that moment (exit 0, a .pvd listing
# only files that are there, a summary saying the run is not finished) and must not disturb the
# solver, which completes as it would alone.
#
# usage: postprocess_while_running.sh BIN_DIR GEOMETRIES_DIR
set -euo pipefail

bin=$1
geometries=$2
source "$(dirname "$0")/common.sh" postprocess_while_running
solver=
trap '[[ -n $solver ]] && kill "$solver" 2>/dev/null; rm -rf "$work"' EXIT
py=/usr/bin/python3

dam_break "$work/run" 0.3

"$bin/bfsph-solve" "$work/run" --threads 1 --quiet >"$work/solve.out" 2>&1 &
solver=$!
# The run exists for a reader once its first snapshot does.
for _ in $(seq 200); do
  [[ -f $work/run/snapshots/snap_000000.h5 ]] && break
  sleep 0.05
done

# One pass: the summary's snapshot count, its status, and that the .pvd names that many files,
# all present.
check_outputs() {
  $py - "$work/run" <<'PY'
import json, os, sys
import xml.etree.ElementTree as ET
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
every = ET.parse(os.path.join(out, "particles.pvd")).getroot().findall(".//DataSet")
sets = [d for d in every if d.get("part") == "0"]  # part 1 is the bed, at every time
missing = [d.get("file") for d in every if not os.path.isfile(os.path.join(out, d.get("file")))]
if len(sets) != s["snapshots"] or missing:
    sys.exit(f"pvd lists {len(sets)} files, summary {s['snapshots']} snapshots, missing {missing}")
print(s["snapshots"], s["status"].replace(" ", "_"))
PY
}

passes=0 partial=0 previous=0
while kill -0 "$solver" 2>/dev/null; do
  "$bin/bfsph-postprocess" "$work/run" --no-plots >"$work/post.log" 2>&1 ||
    fail "pass $((passes + 1)) next to the running solver: $(cat "$work/post.log")"
  result=$(check_outputs) || fail "pass $((passes + 1)): outputs inconsistent: $result"
  read -r count status <<<"$result"
  ((count >= previous)) || fail "pass $((passes + 1)) saw $count snapshots after $previous"
  previous=$count passes=$((passes + 1))
  [[ $status != completed ]] && partial=$((partial + 1))
done
status=0
wait "$solver" || status=$?
solver=
((status == 0)) || fail "the solver next to the postprocess exited with $status: $(tail -3 "$work/solve.out")"
((partial >= 2)) || fail "only $partial passes saw the run unfinished (of $passes); the solve was too quick"

# Afterwards, the whole run, with plots.
"$bin/bfsph-postprocess" "$work/run" >"$work/post.log" 2>&1 || fail "final pass: $(cat "$work/post.log")"
result=$(check_outputs) || fail "final pass: outputs inconsistent: $result"
read -r count status <<<"$result"
[[ $status == completed && $count == 31 ]] || fail "final pass: $count snapshots, status $status"
leftovers=$(find "$work/run" -name '.*.tmp*' | wc -l)
((leftovers == 0)) || fail "$leftovers temporary files left: $(find "$work/run" -name '.*.tmp*')"
echo "postprocess_while_running: PASS: $passes passes during the solve ($partial of an unfinished" \
  "run, up to $previous snapshots), then 31 snapshots, completed"
