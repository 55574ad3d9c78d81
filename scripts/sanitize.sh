#!/usr/bin/env bash
# The sanitizer stage of CI (issue 11), `bash scripts/setup.sh sanitize` (which installs clang-14,
# libclang-rt-14-dev and llvm-14 first). Builds the tree with clang 14, AddressSanitizer and
# UndefinedBehaviorSanitizer (float-cast-overflow included, every report fatal: CMakeLists.txt's
# QUADFAULT_SANITIZE) in $QUADFAULT_ASAN_BUILD_DIR (default build-asan), runs the ctest suite there,
# then fuzzes each reader (tests/fuzz: scenario, matrix, trace CSV) for $QUADFAULT_FUZZ_SECONDS
# (default 60) each. Fails on any failing test, sanitizer report or fuzzer finding.
# `sanitize.sh build` only configures and builds (.ci/run starts it beside the Release tests).
# A finding's input is in $QUADFAULT_ASAN_BUILD_DIR/fuzz-artifacts/: fix the bug and add the input to
# tests/fuzz/regressions/<target>/ (every build's ctest replays those, fuzz_replay_<target>).
set -euo pipefail

case "${1:-}" in
  "" | build) ;;
  *) echo "usage: scripts/sanitize.sh [build]" >&2; exit 2 ;;
esac
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
asan_dir=${QUADFAULT_ASAN_BUILD_DIR:-$root/build-asan}
fuzz_seconds=${QUADFAULT_FUZZ_SECONDS:-60}
jobs=$(nproc)
mkdir -p "$asan_dir"

run_logged() {  # run_logged LOG CMD...: quiet on success, the log's tail on failure
  local log=$1
  shift
  if ! "$@" >"$log" 2>&1; then
    tail -n 80 "$log" >&2
    echo "sanitize: failed: $* (full log: $log)" >&2
    exit 1
  fi
}

# -O1 (AddressSanitizer's advice: fast enough, and cheap to compile on 2 cores), line tables for
# symbolized reports, assertions on (no NDEBUG: Eigen's bounds checks run too).
run_logged "$asan_dir/sanitize-configure.log" env CC=clang-14 CXX=clang++-14 \
  cmake -S "$root" -B "$asan_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  -DQUADFAULT_FUZZ=ON -DQUADFAULT_WERROR=ON
run_logged "$asan_dir/sanitize-build.log" cmake --build "$asan_dir" -j "$jobs"
[[ "${1:-}" == "build" ]] && exit 0

export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The whole suite, nothing excluded: the allocation-counting tests count through AddressSanitizer's
# allocation hook in this build (tests/core/allocation_test.cpp; tests/plant's replaces operator
# new on top of malloc, which ASan serves).
ctest --test-dir "$asan_dir" --output-on-failure -j "$jobs"

# Each libFuzzer target from its seed corpus (the folders tests/fuzz/CMakeLists.txt lists: the
# catalogs, the matrices, the malformed corpus, the regression inputs) for fuzz_seconds. New
# inputs go to fuzz-corpus/<target> (kept between runs of this build tree); tests/fuzz/<target>.dict
# gives libFuzzer the format's keys and tokens. libFuzzer runs on one core, so up to $jobs targets
# fuzz at once (each still fuzz_seconds on a core of its own); the results are reported in order.
artifacts="$asan_dir/fuzz-artifacts"
fuzz() {  # fuzz TARGET: its exit status goes to fuzz-TARGET.status, its output to fuzz-TARGET.log
  local target=$1 corpus="$asan_dir/fuzz-corpus/$1" status=0
  local -a seeds
  mkdir -p "$corpus" "$artifacts"
  mapfile -t seeds <"$asan_dir/tests/fuzz/${target}_seeds.txt"
  "$asan_dir/tests/fuzz/${target}_fuzz" -max_total_time="$fuzz_seconds" -timeout=20 -rss_limit_mb=2048 \
    -dict="$root/tests/fuzz/$target.dict" -artifact_prefix="$artifacts/$target-" -print_final_stats=1 \
    "$corpus" "${seeds[@]}" >"$asan_dir/fuzz-$target.log" 2>&1 || status=$?
  echo "$status" >"$asan_dir/fuzz-$target.status"
}
targets=(scenario matrix trace_csv)
for target in "${targets[@]}"; do
  rm -f "$asan_dir/fuzz-$target.status"
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
  fuzz "$target" &
done
wait
for target in "${targets[@]}"; do
  log="$asan_dir/fuzz-$target.log"
  if [[ $(cat "$asan_dir/fuzz-$target.status" 2>/dev/null) != 0 ]]; then
    tail -n 80 "$log" >&2
    echo "sanitize: fuzz target $target found a failure; its input is in $artifacts (full log: $log)" >&2
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  echo "fuzz $target: $runs inputs in $fuzz_seconds s, no finding (corpus: $(ls "$asan_dir/fuzz-corpus/$target" | wc -l) new inputs kept)"
done
