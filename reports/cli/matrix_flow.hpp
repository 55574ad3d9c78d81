#pragma once
// The steps `matrix run`, `matrix merge` and `paper` share.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/output_lock.hpp"
#include "quadfault/matrix/runner.hpp"

namespace quadfault::cli {

struct MatrixRunRequest {
  std::filesystem::path matrix_file;
  std::filesystem::path catalog;   ///< empty: the built-in catalog
  std::optional<plant::PlantKind> plant;  ///< --plant: instead of the file's `plant:`
  matrix::RunOptions options;
};

/// Parses the matrix file with the command line's catalog (a folder, which wins over the file's
/// `catalog:`; empty: the file's, else the built-in one) and plant choice.
[[nodiscard]] matrix::MatrixSpec load_matrix(const std::filesystem::path& matrix_file,
                                             const std::filesystem::path& catalog,
                                             std::optional<plant::PlantKind> plant);

/// Parses, expands and runs the matrix (or its shard); for a whole run, aggregates and prints the
/// summary and gates. Returns the exit code (0 gates hold, 1 some fail).
int run_matrix(const MatrixRunRequest& request);

/// Checks out_dir (check_output_dir against inputs) and takes its OutputLock; a folder another
/// run holds is a UsageError naming the holder.
[[nodiscard]] matrix::OutputLock lock_output(const std::filesystem::path& out_dir,
                                             const std::vector<std::filesystem::path>& inputs);
/// Aggregates finished cells in out_dir (plots on `threads` threads, 0: the machine's cores), prints
/// the summary and the gates, returns the exit code.
int finish_matrix(const matrix::MatrixSpec& spec, const std::vector<matrix::Cell>& cells,
                  const std::filesystem::path& out_dir, int threads);

}  // namespace quadfault::cli
