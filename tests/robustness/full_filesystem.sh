#!/usr/bin/env bash
# A real full file system (ENOSPC, not a per-file size limit): the run's folder is a small tmpfs
# mounted in a private mount namespace. The solver must stop with one clear error, leave every
# file it wrote readable and no temporary behind, and, once there is room again, continue with
# --restart to the same final snapshot as a run that never ran out of space. The postprocess,
# likewise: one clear error, the files before it whole, then all of it once there is room; and
# the preprocessor leaves nothing.
#
# usage: full_filesystem.sh BIN_DIR GEOMETRIES_DIR   (exit 77, skipped, without root or unshare)
set -euo pipefail

bin=$(cd "$1" && pwd)
geometries=$2
here=$(cd "$(dirname "$0")" && pwd)
skip() {
  echo "full_filesystem: SKIPPED: $*"
  exit 77
}
[[ $(id -u) == 0 ]] || skip "mounting a tmpfs needs root"
command -v unshare >/dev/null || skip "no unshare"
unshare -m true 2>/dev/null || skip "no private mount namespace here"

source "$here/common.sh" full_filesystem

# 11 snapshots of ~46 kB, a 133 kB checkpoint after every step (two copies while it is replaced):
# 700 kB holds the case, run.h5 and the first few snapshots, not the run.
dam_break "$work/ref" 0.1 --set time.checkpoint_interval=0
"$bin/bfsph-solve" "$work/ref" --threads 1 --quiet >"$work/ref.log" 2>&1 ||
  fail "reference run: $(cat "$work/ref.log")"
mkdir "$work/full"

export bin work here
unshare -m bash -euo pipefail -c '
  fail() { echo "full_filesystem: FAIL: $*" >&2; exit 1; }
  out=$work/full
  mount -t tmpfs -o size=100k tmpfs "$out" || exit 77
  # The preprocessor first: its outputs appear together or not at all.
  status=0
  "$bin/bfsph-preprocess" "$work/ref/case.resolved.toml" -o "$out/pre" >"$work/pre.log" 2>&1 || status=$?
  ((status == 2)) || fail "the preprocess on a full disk exited with $status: $(cat "$work/pre.log")"
  [[ $(grep -c . "$work/pre.log") == 1 ]] && grep -q "error: $out/pre/.*disk full" "$work/pre.log" ||
    fail "the preprocess on a full disk said: $(cat "$work/pre.log")"
  [[ -z $(ls -A "$out/pre") ]] || fail "the preprocess left files on the full disk: $(ls -A "$out/pre")"
  rm -rf "$out/pre"
  mount -o remount,size=700k "$out"
  cp "$work/ref/case.h5" "$out/"
  status=0
  "$bin/bfsph-solve" "$out" --threads 1 --quiet >"$work/full.log" 2>&1 || status=$?
  ((status == 3)) || fail "a solve on the full file system exited with $status: $(tail -3 "$work/full.log")"
  errors=$(grep -c "error:" "$work/full.log" || true)
  ((errors == 1)) || fail "$errors error lines: $(grep error: "$work/full.log")"
  grep "error:" "$work/full.log" | grep -q "$out/.*disk full" ||
    fail "the error does not name a file of OUT and the full disk: $(grep error: "$work/full.log")"
  /usr/bin/python3 "$here/h5_check.py" readable "$out" >/dev/null || fail "a .h5 file in OUT does not read"
  snaps=$(ls "$out/snapshots" | wc -l)
  ((snaps >= 1 && snaps < 11)) || fail "$snaps snapshots before the disk was full"
  leftovers=$(find "$out" -name ".*.tmp*" | wc -l)
  ((leftovers == 0)) || fail "$leftovers temporary files left"
  run_status=$(/usr/bin/python3 -c "import h5py, sys; s = h5py.File(sys.argv[1]).attrs[\"status\"]
print(s.decode() if isinstance(s, bytes) else s)" "$out/run.h5")
  [[ $run_status == failed:*disk\ full* ]] || fail "run.h5 status is \"$run_status\""

  # Room again: the run continues from its checkpoint to the uninterrupted run'"'"'s last snapshot.
  mount -o remount,size=4m "$out"
  "$bin/bfsph-solve" "$out" --threads 1 --quiet --restart >>"$work/full.log" 2>&1 ||
    fail "the restart with room again: $(tail -3 "$work/full.log")"
  /usr/bin/python3 "$here/h5_check.py" same "$work/ref/snapshots/snap_000010.h5" \
    "$out/snapshots/snap_000010.h5" || fail "the final snapshot differs from the uninterrupted run"

  # The postprocess on a disk with room for a few of its .vtu files: one error naming the file
  # that did not fit, the .vtu files before it whole, no temporaries; then, with room, all of it.
  used=$(df -k --output=used "$out" | tail -1)
  mount -o remount,size=$((used + 150))k "$out"
  status=0
  "$bin/bfsph-postprocess" "$out" >"$work/post.log" 2>&1 || status=$?
  ((status == 2)) || fail "the postprocess on a full disk exited with $status: $(cat "$work/post.log")"
  errors=$(grep -c "error:" "$work/post.log" || true)
  ((errors == 1)) || fail "$errors error lines from the postprocess: $(cat "$work/post.log")"
  grep "error:" "$work/post.log" | grep -q "$out/.*disk full" ||
    fail "the postprocess error does not name a file of OUT and the full disk: $(cat "$work/post.log")"
  vtus=$(ls "$out/vtk" | wc -l)
  ((vtus >= 1 && vtus < 11)) || fail "$vtus .vtu files before the disk was full"
  for v in "$out"/vtk/*.vtu; do
    [[ $(tail -c 12 "$v") == *"</VTKFile>"* ]] || fail "$(basename "$v") is not a whole VTK file"
  done
  leftovers=$(find "$out" -name ".*.tmp*" | wc -l)
  ((leftovers == 0)) || fail "$leftovers temporary files left by the postprocess"
  mount -o remount,size=16m "$out"
  "$bin/bfsph-postprocess" "$out" >"$work/post.log" 2>&1 ||
    fail "the postprocess with room again: $(cat "$work/post.log")"
  grep -q "11 snapshots" "$work/post.log" || fail "the postprocess with room again: $(cat "$work/post.log")"
  echo "full_filesystem: PASS: the solve stopped with one error after $snaps snapshots," \
    "\"$run_status\"; the restart reproduces the final snapshot; the postprocess stopped with one" \
    "error after $vtus .vtu files and completed with room again"
'
