// Flies fig7b with dob from the installed paper matrix. Expected: the paper matrix has 10 studies x
// {dob, bs, bs-hi, pid, se3, indi} = 60 cells, and fig7b~dob completes with SSE 1.49 % (README's table, the in-tree
// result; the flight is deterministic, so an installed build must give the same figure). The same
// flight through the umbrella header's fly-and-judge path gives the same figure.
#include <cmath>
#include <cstdio>
#include <string>

#include "quadfault/quadfault.hpp"

int main() {
  namespace qm = quadfault::matrix;
  const std::string data = QUADFAULT_DATA_DIR;
  const qm::MatrixSpec spec =
      qm::parse_matrix_file(data + "/reports/matrices/paper.yaml", data + "/faults/catalog");
  const std::vector<qm::Cell> cells = qm::expand(spec);
  if (cells.size() != 60) {
    std::printf("expected 60 cells, got %zu\n", cells.size());
    return 1;
  }
  for (const qm::Cell& cell : cells) {
    if (cell.id != "fig7b~dob") continue;
    const qm::CellRun run = qm::run_cell(cell, spec.digest);
    const auto& sse = run.result.metrics.sse_abs_pct;
    std::printf("%s: %s, sse %.4f %%\n", cell.id.c_str(), run.result.outcome.c_str(),
                sse.ok() ? *sse.value() : -1.0);
    const auto judged = qm::fly_and_judge(quadfault::faults::parse_scenario_file(data + "/faults/catalog/fig7b.yaml"), "dob",
                                          quadfault::core::default_gains("dob"), /*paired=*/false);
    const auto& direct = judged.step.sse_abs_pct;
    std::printf("fly_and_judge: sse %.4f %%\n", direct.ok() ? *direct.value() : -1.0);
    return run.result.outcome == "completed" && sse.ok() && std::abs(*sse.value() - 1.49) < 0.005 && direct.ok() &&
                   *direct.value() == *sse.value()
               ? 0
               : 1;
  }
  std::printf("no cell fig7b~dob\n");
  return 1;
}
