#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer harnesses of tests/fuzz with clang++ and runs each for a
# bounded time from the seeds in tests/fuzz/corpus/<target>/. New inputs go to
# BUILD/corpus/<target>/ (the seeds stay as committed), crashes to BUILD/artifacts/<target>/.
# The HDF5 readers' harness edits the files of a small real run, made here with the release
# binaries in BIN (BUILD/h5_run).
# usage: fuzz.sh BUILD SECONDS JOBS BIN [TARGET...]
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
jobs=${3:-1}
bin=${4:-build/bin}
shift $(($# < 4 ? $# : 4))
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(case_config bed_profile_table bed_profile_cad h5_readers)
cmake -S tests/fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build" -j "$jobs"

# A stopped run of the flat dam break: case.h5, run.h5, a checkpoint and snapshots.
run="$build/h5_run"
if [[ ! -f $run/checkpoint.h5 ]]; then
  rm -rf "$run"
  "$bin/bfsph-preprocess" geometries/dam_break_flat/case.toml --set particles.dx=0.0292 \
    --set time.end=0.03 --set time.output_interval=0.01 --set time.checkpoint_interval=0 \
    -o "$run" >/dev/null
  "$bin/bfsph-solve" "$run" --threads 1 --max-steps 3 --quiet >/dev/null
fi
export BFSPH_FUZZ_H5_RUN=$run
# gmsh's own leaks are not ours to fix (tests/fuzz/lsan.supp says which).
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan.supp

status=0
for target in "${targets[@]}"; do
  mkdir -p "$build/corpus/$target" "$build/artifacts/$target"
  dict=()
  [[ -f tests/fuzz/$target.dict ]] && dict=(-dict="tests/fuzz/$target.dict")
  # gmsh holds on to memory across thousands of imports in one process (each input alone takes
  # 0.2 s and 95 MB; after 8 000 of them the process was at 2 GB and slow): the CAD harness runs
  # in libFuzzer's fork mode, in children it restarts, still stopping at a crash, timeout or OOM.
  mode=()
  [[ $target == bed_profile_cad ]] && mode=(-fork=1 -ignore_crashes=0 -ignore_timeouts=0 -ignore_ooms=0)
  echo "fuzz: $target for ${seconds} s"
  # rss_limit: the parsers read small files; a run that needs more has a leak or a blow-up.
  # timeout: no input of a few hundred bytes may take 20 s.
  if ! "$build/fuzz_$target" "$build/corpus/$target" "tests/fuzz/corpus/$target" "${dict[@]}" \
    "${mode[@]}" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target/" 2>"$build/$target.log"; then
    status=1
    echo "fuzz: $target FAILED; the input is in $build/artifacts/$target/, the report in $build/$target.log"
  fi
  grep -E "^#[0-9]+[[:space:]]+DONE|^Done|^stat::peak_rss_mb" "$build/$target.log" || true
  grep -E "^#[0-9]+" "$build/$target.log" | tail -1 | grep -oE "cov: [0-9]+ ft: [0-9]+ corp: [0-9]+" || true
done
exit $status
