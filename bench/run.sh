#!/usr/bin/env bash
# Runs the benchmark suites and writes Google Benchmark JSON plus a Markdown table of the medians
# against the targets (bench/targets.json) into REPORT_DIR/bench/, then the control-step latency
# distributions of every registered controller (controller_latency: latency.json, appended to
# bench.md).
#   bench/run.sh BUILD_DIR REPORT_DIR [--compare BASELINE_DIR] [extra Google Benchmark arguments]
# --compare: a Mann-Whitney U test of every benchmark against an earlier run's output folder
# (bench_compare; written to REPORT_DIR/bench/compare.md and appended to bench.md).
# Environment: QUADFAULT_BENCH_REPETITIONS (default 10) repetitions per benchmark; the table
# reports medians over them (the machine may be shared and noisy); QUADFAULT_LATENCY_STEPS
# (default 1000000) timed steps per latency distribution.
set -euo pipefail

if (($# < 2)); then
  echo "usage: bench/run.sh BUILD_DIR REPORT_DIR [--compare BASELINE_DIR] [extra benchmark args]" >&2
  exit 2
fi
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=$1
report_dir=$2
shift 2
baseline=""
if (($# >= 1)) && [[ "$1" == "--compare" ]]; then
  if (($# < 2)) || [[ ! -d "$2" ]]; then
    echo "bench: --compare needs an earlier output folder (REPORT_DIR or REPORT_DIR/bench)" >&2
    exit 2
  fi
  baseline=$(cd "$2" && pwd)
  shift 2
fi
out_dir="$report_dir/bench"
repetitions=${QUADFAULT_BENCH_REPETITIONS:-10}
# The run writes out_dir/*_bench.json: a baseline read from the same folder would be overwritten
# (a sibling such as REPORT2 is another folder). Checked before anything is created.
out_abs=$(realpath -m "$out_dir")
if [[ -n "$baseline" && ("$out_abs" == "$baseline" || "$out_abs" == "$baseline/bench") ]]; then
  echo "bench: --compare $baseline is this run's own output folder; copy it elsewhere first" >&2
  exit 2
fi
mkdir -p "$out_dir"

json_files=()
for bench in controller_bench plant_bench matrix_bench; do
  exe="$build_dir/bench/$bench"
  if [[ ! -x "$exe" ]]; then
    echo "bench: $exe not built, skipped" >&2
    continue
  fi
  echo "bench: $bench ($repetitions repetitions)" >&2
  # Every repetition stays in the JSON (for --compare); the console shows the aggregates.
  "$exe" --benchmark_repetitions="$repetitions" --benchmark_display_aggregates_only=true \
    --benchmark_out="$out_dir/$bench.json" --benchmark_out_format=json "$@"
  json_files+=("$out_dir/$bench.json")
done
if ((${#json_files[@]} == 0)); then
  echo "bench: no benchmark executable in $build_dir/bench" >&2
  exit 1
fi
"$build_dir/bench/bench_table" --targets "$root/bench/targets.json" --out "$out_dir/bench.md" "${json_files[@]}"
if [[ -x "$build_dir/bench/controller_latency" ]]; then
  echo "bench: controller_latency (${QUADFAULT_LATENCY_STEPS:-1000000} steps per distribution)" >&2
  "$build_dir/bench/controller_latency" --catalog "$root/faults/catalog" --steps "${QUADFAULT_LATENCY_STEPS:-1000000}" \
    --json "$out_dir/latency.json" --md "$out_dir/latency.md"
  { echo; cat "$out_dir/latency.md"; } >>"$out_dir/bench.md"
fi
if [[ -n "$baseline" ]]; then
  "$build_dir/bench/bench_compare" --baseline "$baseline" --current "$out_dir" --out "$out_dir/compare.md"
  { echo; cat "$out_dir/compare.md"; } >>"$out_dir/bench.md"
fi
echo "bench: wrote $out_dir/bench.md" >&2
