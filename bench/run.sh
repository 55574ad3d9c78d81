#!/usr/bin/env bash
# Runs the benchmark suites and writes Google Benchmark JSON plus a Markdown table of the medians
# against the targets (bench/targets.json) into REPORT_DIR/bench/.
#   bench/run.sh BUILD_DIR REPORT_DIR [extra Google Benchmark arguments]
# Environment: QUADFAULT_BENCH_REPETITIONS (default 10) repetitions per benchmark; the table
# reports medians over them (the machine may be shared and noisy).
set -euo pipefail

if (($# < 2)); then
  echo "usage: bench/run.sh BUILD_DIR REPORT_DIR [extra benchmark args]" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=$1
report_dir=$2
shift 2
out_dir="$report_dir/bench"
repetitions=${QUADFAULT_BENCH_REPETITIONS:-10}
mkdir -p "$out_dir"

json_files=()
for bench in controller_bench plant_bench matrix_bench; do
  exe="$build_dir/bench/$bench"
  if [[ ! -x "$exe" ]]; then
    echo "bench: $exe not built, skipped" >&2
    continue
  fi
  echo "bench: $bench ($repetitions repetitions)" >&2
  "$exe" --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
    --benchmark_out="$out_dir/$bench.json" --benchmark_out_format=json "$@"
  json_files+=("$out_dir/$bench.json")
done
if ((${#json_files[@]} == 0)); then
  echo "bench: no benchmark executable in $build_dir/bench" >&2
  exit 1
fi
"$build_dir/bench/bench_table" --targets "$root/bench/targets.json" --out "$out_dir/bench.md" "${json_files[@]}"
echo "bench: wrote $out_dir/bench.md" >&2
