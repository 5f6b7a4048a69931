#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer harnesses of tests/fuzz with clang++ and runs each for a
# bounded time from the seeds in tests/fuzz/corpus/<target>/. New inputs go to
# BUILD/corpus/<target>/ (the seeds stay as committed), crashes to BUILD/artifacts/<target>/.
# usage: fuzz.sh BUILD SECONDS JOBS
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
jobs=${3:-1}
cmake -S tests/fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$build" -j "$jobs"
status=0
for target in case_config bed_profile_table; do
  mkdir -p "$build/corpus/$target" "$build/artifacts/$target"
  dict=()
  [[ -f tests/fuzz/$target.dict ]] && dict=(-dict="tests/fuzz/$target.dict")
  echo "fuzz: $target for ${seconds} s"
  # rss_limit: the parsers read small files; a run that needs more has a leak or a blow-up.
  if ! "$build/fuzz_$target" "$build/corpus/$target" "tests/fuzz/corpus/$target" "${dict[@]}" \
    -max_total_time="$seconds" -rss_limit_mb=1024 -max_len=16384 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$target/" 2>"$build/$target.log"; then
    status=1
    echo "fuzz: $target FAILED; the input is in $build/artifacts/$target/, the report in $build/$target.log"
  fi
  grep -E "^#[0-9]+[[:space:]]+DONE|^Done|^stat::peak_rss_mb" "$build/$target.log" || true
done
exit $status
