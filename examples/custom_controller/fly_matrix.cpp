// Registers "pd" beside the built-in controllers, runs a fault matrix and writes its report, as
// `quadfault matrix run` does:  fly_matrix MATRIX.yaml OUT_DIR [THREADS]
// Scenario names resolve in the installed catalog (quadfault_DATA_DIR/faults/catalog) unless the
// matrix file names its own `catalog:`. Exit 0: every gate holds; 1: a gate fails; 2: bad input.
#include <cstdio>
#include <exception>
#include <string>

#include <quadfault/faults/scenario_error.hpp>
#include <quadfault/matrix/aggregate.hpp>
#include <quadfault/matrix/cells.hpp>
#include <quadfault/matrix/matrix_parser.hpp>
#include <quadfault/matrix/runner.hpp>

#include "pd_controller.hpp"

int main(int argc, char** argv) {
  namespace qm = quadfault::matrix;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MATRIX.yaml OUT_DIR [THREADS]\n", argv[0]);
    return 2;
  }
  pd_example::register_pd_controller();
  try {
    const qm::MatrixSpec spec = qm::parse_matrix_file(argv[1], QUADFAULT_CATALOG_DIR);
    const std::vector<qm::Cell> cells = qm::expand(spec);
    qm::RunOptions options;
    options.out_dir = argv[2];
    options.threads = argc > 3 ? std::stoi(argv[3]) : 0;
    const qm::RunCounts counts = qm::run_cells(spec, cells, options);
    const qm::AggregateSummary summary =
        qm::write_outputs(spec, cells, qm::read_cell_results(spec, cells, options.out_dir), options.out_dir);
    std::printf("%s\n", summary.summary_markdown.c_str());
    for (const qm::GateResult& gate : summary.gates)
      std::printf("gate %-28s %s\n", gate.name.c_str(), gate.holds ? "holds" : "FAILS");
    std::printf("%zu cells, %zu flown; report: %s/index.md\n", counts.total, counts.flown, argv[2]);
    return summary.all_gates_hold ? 0 : 1;
  } catch (const quadfault::faults::ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
}
