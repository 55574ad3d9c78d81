#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root): installs the missing Debian packages,
# configures and builds Release, then runs one job.
#   scripts/setup.sh run     build, then fly the paper's catalog and write the report (the main job)
#   scripts/setup.sh test    build, then run the whole test suite through ctest
#   scripts/setup.sh bench   build, then run the Google Benchmark suites and the latency distributions
#                            (bench --compare BASELINE_DIR: which benchmarks moved against an earlier run)
#   scripts/setup.sh build   build only
#   scripts/setup.sh sanitize  the sanitizer stage of CI (scripts/sanitize.sh): a clang 14 ASan + UBSan
#                            build in build-asan runs the ctest suite, then fuzzes each reader
#                            (sanitize build: only that build)
# Idempotent and quiet when everything is present; build logs go to $BUILD_DIR/setup-*.log.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-run}
shift || true
# A bad mode or --compare folder is refused before anything is installed or built.
case "$mode" in
  run | test | build | sanitize) ;;
  bench)
    if [[ "${1:-}" == "--compare" && ! -d "${2:-}" ]]; then
      echo "setup: bench --compare needs an earlier output folder (REPORT_DIR or REPORT_DIR/bench)" >&2
      exit 2
    fi ;;
  *) echo "usage: scripts/setup.sh run|test|bench|build|sanitize" >&2; exit 2 ;;
esac
build_dir=${QUADFAULT_BUILD_DIR:-$root/build}
jobs=$(nproc)

packages=(build-essential cmake g++ libeigen3-dev libbullet-dev libyaml-cpp-dev nlohmann-json3-dev
          libcli11-dev libfmt-dev libgtest-dev googletest libbenchmark-dev gnuplot-nox locales)
# The sanitizer stage also needs clang 14 with its sanitizer and libFuzzer runtimes and the symbolizer.
[[ "$mode" == "sanitize" ]] && packages+=(clang-14 libclang-rt-14-dev llvm-14)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# TraceCsv.IgnoresTheGlobalLocale writes numbers under a German locale (decimal comma).
if ! locale -a 2>/dev/null | grep -qix 'de_DE.utf8'; then
  echo "setup: generating the de_DE.UTF-8 locale"
  sed -i 's/^# *de_DE\.UTF-8 UTF-8$/de_DE.UTF-8 UTF-8/' /etc/locale.gen
  grep -q '^de_DE\.UTF-8 UTF-8$' /etc/locale.gen || echo 'de_DE.UTF-8 UTF-8' >>/etc/locale.gen
  locale-gen >/dev/null
fi

# A ccache on the machine caches every build tree's compilations (the first configure of a tree
# picks the launcher up from the environment).
if command -v ccache >/dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}
  export CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-ccache}
fi
[[ "$mode" == "sanitize" ]] && exec bash "$root/scripts/sanitize.sh" "$@"

werror=OFF
[[ "${CI:-}" == "true" ]] && werror=ON
mkdir -p "$build_dir"
run_logged() {  # run_logged LOG CMD...: quiet on success, the log on failure
  local log=$1
  shift
  if ! "$@" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "setup: failed: $* (full log: $log)" >&2
    exit 1
  fi
}
run_logged "$build_dir/setup-configure.log" cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
  -DQUADFAULT_WERROR="$werror"
run_logged "$build_dir/setup-build.log" cmake --build "$build_dir" -j "$jobs"

cli="$build_dir/reports/cli/quadfault"
case "$mode" in
  build) ;;
  run) exec "$cli" paper --out "${QUADFAULT_REPORT_DIR:-$root/report}" "$@" ;;
  test) exec ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@" ;;
  bench) exec "$root/bench/run.sh" "$build_dir" "${QUADFAULT_REPORT_DIR:-$root/report}" "$@" ;;
esac
