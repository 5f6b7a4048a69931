# Sourced by the robustness scripts: a scratch folder removed on exit, fail(), and the short,
# coarse dam break they all run. Needs $bin and $geometries set.
#   source common.sh NAME   (NAME prefixes the messages and the scratch folder)
test_name=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/bfsph-$test_name.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail_context=${fail_context:-}  # e.g. "seed 101", shown with every failure
fail() {
  echo "$test_name: FAIL${fail_context:+ ($fail_context)}: $*" >&2
  exit 1
}

# dam_break OUT END [--set K=V ...]: the dam break at dx = 0.0073 m (1 538 particles) to END
# seconds, a snapshot every 0.01 s, preprocessed into OUT.
dam_break() {
  local out=$1 end=$2
  shift 2
  "$bin/bfsph-preprocess" "$geometries/dam_break_flat/case.toml" --set particles.dx=0.0073 \
    --set time.end="$end" --set time.output_interval=0.01 "$@" -o "$out" \
    >"$work/preprocess.log" 2>&1 || fail "preprocess: $(cat "$work/preprocess.log")"
}
