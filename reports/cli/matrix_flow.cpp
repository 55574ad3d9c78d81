#include "matrix_flow.hpp"

#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "output_paths.hpp"
#include "quadfault/matrix/aggregate.hpp"
#include "quadfault/matrix/matrix_parser.hpp"
#include "quadfault/matrix/output_lock.hpp"

namespace quadfault::cli {

int finish_matrix(const matrix::MatrixSpec& spec, const std::vector<matrix::Cell>& cells,
                  const std::filesystem::path& out_dir, int threads) {
  const auto results = matrix::read_cell_results(spec, cells, out_dir);
  const matrix::AggregateSummary summary = matrix::write_outputs(spec, cells, results, out_dir, threads);
  // The table against the paper, when the matrix has a paper study (a header alone says nothing).
  if (summary.summary_rows > 0) std::cout << summary.summary_markdown << "\n";
  for (const auto& gate : summary.gates) {
    std::cout << fmt::format("gate {:<28} {}  ({} checked){}\n", gate.name, gate.holds ? "holds" : "FAILS",
                             gate.checked, gate.holds ? "" : ": " + gate.failures.front());
  }
  std::cout << fmt::format("report: {}\n", (out_dir / "index.md").string());
  return summary.all_gates_hold ? kExitOk : kExitGateFailed;
}

matrix::MatrixSpec load_matrix(const std::filesystem::path& matrix_file, const std::filesystem::path& catalog,
                               std::optional<plant::PlantKind> plant) {
  if (!catalog.empty()) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(catalog, ec);
    if (!std::filesystem::is_directory(status))
      throw UsageError(fmt::format("--catalog '{}': {}", catalog.string(),
                                   std::filesystem::exists(status) ? "is not a folder" : "does not exist"));
  }
  matrix::MatrixSpec spec = matrix::parse_matrix_file(matrix_file, default_catalog_dir(), catalog);
  if (plant) matrix::choose_plant(spec, *plant);
  return spec;
}

matrix::OutputLock lock_output(const std::filesystem::path& out_dir, const std::vector<std::filesystem::path>& inputs) {
  check_output_dir("--out", out_dir.string(), inputs);
  try {
    return matrix::OutputLock(out_dir);
  } catch (const matrix::OutputBusy& e) {
    throw UsageError(e.what());
  }
}

int run_matrix(const MatrixRunRequest& request) {
  const matrix::MatrixSpec spec = load_matrix(request.matrix_file, request.catalog, request.plant);
  const std::vector<matrix::Cell> cells = matrix::expand(spec);
  const matrix::OutputLock lock = lock_output(request.options.out_dir, {request.matrix_file, spec.catalog_dir});
  matrix::check_no_other_matrix(spec, request.options.out_dir);
  if (!request.options.shard) matrix::check_outputs_writable(spec, request.options.out_dir);
  const matrix::RunCounts counts = matrix::run_cells(spec, cells, request.options);
  std::cerr << fmt::format("matrix {}: {} cells, {} flown, {} already done\n", spec.name, counts.total, counts.flown,
                           counts.skipped);
  if (request.options.shard) {
    std::cout << fmt::format("shard {}/{} written to {}; merge the shards with `quadfault matrix merge`\n",
                             request.options.shard->index, request.options.shard->count,
                             request.options.out_dir.string());
    return kExitOk;
  }
  return finish_matrix(spec, cells, request.options.out_dir, request.options.threads);
}

}  // namespace quadfault::cli
