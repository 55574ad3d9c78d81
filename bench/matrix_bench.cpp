// Matrix throughput (issue 7, issue 15): the repo's paper matrix (reports/matrices/paper.yaml,
// catalog faults/catalog: every study x {dob, bs, bs-hi}) run by quadfault::matrix::run_cells with
// 1 and 2 worker threads into a temporary folder, trace CSVs included as the matrix asks, on the
// Bullet plant (BM_Matrix) and on the reference plant (BM_MatrixReference, as `matrix run --plant
// reference` flies it). The counter cells_per_s is cells / wall-clock seconds of run_cells; the
// speed-ups are medians of the same run (bench_table's ratio rows, bench/targets.json).
// QUADFAULT_BENCH_MATRIX and QUADFAULT_BENCH_CATALOG name another matrix and catalog (the sanitizer
// build's smoke run flies a two-cell matrix: bench/CMakeLists.txt).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/matrix_parser.hpp"
#include "quadfault/matrix/runner.hpp"

namespace qm = quadfault::matrix;
namespace fs = std::filesystem;

namespace {

/// The environment variable's value, or fallback when it is unset or empty.
std::string env_or(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

/// A folder of this process under the system's temporary folder, removed when it goes.
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("quadfault-matrix-bench-" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

void matrix_throughput(benchmark::State& state, quadfault::plant::PlantKind plant) {
  const int workers = static_cast<int>(state.range(0));
  std::vector<qm::Cell> cells;
  qm::MatrixSpec spec;
  try {
    spec = qm::parse_matrix_file(env_or("QUADFAULT_BENCH_MATRIX", QUADFAULT_PAPER_MATRIX),
                                 env_or("QUADFAULT_BENCH_CATALOG", QUADFAULT_CATALOG_DIR));
    qm::choose_plant(spec, plant);
    cells = qm::expand(spec);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const TempDir out;
  qm::RunOptions options;
  options.out_dir = out.path;
  options.threads = workers;
  options.resume = false;  // every iteration flies every cell
  options.progress_bar = false;
  double wall_s = 0.0;
  std::size_t flown = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    try {
      flown += qm::run_cells(spec, cells, options).flown;
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (flown != cells.size() * static_cast<std::size_t>(state.iterations()))
    state.SkipWithError("run_cells did not fly every cell");
  state.SetItemsProcessed(static_cast<benchmark::IterationCount>(flown));
  state.counters["cells"] = static_cast<double>(cells.size());
  // The worker threads do the work, so the rate is over wall-clock time, not this thread's CPU time.
  state.counters["cells_per_s"] = static_cast<double>(flown) / wall_s;
}

void BM_Matrix(benchmark::State& state) { matrix_throughput(state, quadfault::plant::PlantKind::bullet); }
void BM_MatrixReference(benchmark::State& state) { matrix_throughput(state, quadfault::plant::PlantKind::reference); }

}  // namespace

// One iteration is one whole matrix (about a second per worker): repetitions give the spread.
BENCHMARK(BM_Matrix)->ArgName("workers")->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MatrixReference)->ArgName("workers")->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
