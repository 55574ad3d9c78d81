// Registers "pd" beside the built-in controllers, runs a fault matrix and writes its report, as
// `quadfault matrix run` does:  fly_matrix MATRIX.yaml OUT_DIR [THREADS]
// Scenario names resolve in the installed catalog (quadfault_DATA_DIR/faults/catalog) unless the
// matrix file names its own `catalog:`. Exit 0: every gate holds; 1: a gate fails; 2: bad input.
#include <charconv>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>

#include <quadfault/faults/scenario_error.hpp>
#include <quadfault/matrix/aggregate.hpp>
#include <quadfault/matrix/cells.hpp>
#include <quadfault/matrix/matrix_parser.hpp>
#include <quadfault/matrix/output_lock.hpp>
#include <quadfault/matrix/runner.hpp>

#include "pd_controller.hpp"

/// THREADS: 0 (one per core) to 1024, as `quadfault matrix run -j`; nothing else, not even "4x".
std::optional<int> parse_threads(const char* text) {
  int threads = -1;
  const char* end = text + std::strlen(text);
  const auto [stop, ec] = std::from_chars(text, end, threads);
  if (ec != std::errc{} || stop != end || threads < 0 || threads > 1024) return std::nullopt;
  return threads;
}

int main(int argc, char** argv) {
  namespace qm = quadfault::matrix;
  const std::optional<int> threads = argc > 3 ? parse_threads(argv[3]) : std::optional(0);
  if (argc < 3 || argc > 4 || !threads) {
    std::fprintf(stderr, "usage: %s MATRIX.yaml OUT_DIR [THREADS: 0 (one per core) to 1024]\n", argv[0]);
    return 2;
  }
  pd_example::register_pd_controller();
  try {
    const qm::MatrixSpec spec = qm::parse_matrix_file(argv[1], QUADFAULT_CATALOG_DIR);
    const std::vector<qm::Cell> cells = qm::expand(spec);
    qm::RunOptions options;
    options.out_dir = argv[2];
    options.threads = *threads;
    const qm::RunCounts counts = qm::run_cells(spec, cells, options);
    const qm::AggregateSummary summary =
        qm::write_outputs(spec, cells, qm::read_cell_results(spec, cells, options.out_dir), options.out_dir);
    if (summary.summary_rows > 0) std::printf("%s\n", summary.summary_markdown.c_str());
    for (const qm::GateResult& gate : summary.gates)
      std::printf("gate %-28s %s\n", gate.name.c_str(), gate.holds ? "holds" : "FAILS");
    std::printf("%zu cells, %zu flown; report: %s/index.md\n", counts.total, counts.flown, argv[2]);
    return summary.all_gates_hold ? 0 : 1;
  } catch (const std::exception& e) {
    // Bad input (exit 2): the matrix or a scenario file, an OUT_DIR that cannot be created or
    // written, a file in it that is not a cell file. Anything else is an internal error (exit 3).
    const bool bad_input = dynamic_cast<const quadfault::faults::ScenarioError*>(&e) ||
                           dynamic_cast<const qm::OutputUnusable*>(&e) || dynamic_cast<const qm::CorruptCellFile*>(&e);
    std::fprintf(stderr, "%s: %s\n", bad_input ? "error" : "internal error", e.what());
    return bad_input ? 2 : 3;
  }
}
