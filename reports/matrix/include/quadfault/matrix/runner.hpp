#pragma once
// Runs a matrix's cells on worker threads, writing each cell's files atomically as it finishes:
// an interrupted run resumes by skipping cells whose file holds the same matrix digest.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadfault/matrix/cells.hpp"

namespace quadfault::matrix {

/// Slice K of N (1-based K): the cells whose index % N == K - 1.
struct Shard {
  int index = 1;
  int count = 1;
};
/// Parses "K/N"; throws std::invalid_argument naming the text.
[[nodiscard]] Shard parse_shard(const std::string& text);

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 0;               ///< 0: the machine's cores
  std::optional<Shard> shard;
  bool resume = true;            ///< skip cells already written by a run of the same digest
  bool progress_bar = false;     ///< draw a terminal bar on stderr (else plain periodic lines)
};

struct RunCounts {
  std::size_t total = 0;    ///< cells in this shard
  std::size_t skipped = 0;  ///< found finished on disk
  std::size_t flown = 0;
};

/// The cells of `shard` (all cells without one).
[[nodiscard]] std::vector<const Cell*> select_shard(const std::vector<Cell>& cells, const std::optional<Shard>& shard);

/// Runs the selected cells; writes OUT/cells/<id>.json (and <id>.trace.csv when the matrix stores
/// traces) and, for a shard, OUT/shard-K-of-N.json listing its cell ids.
/// Throws std::runtime_error if an output cannot be written (cells that fail to fly do not throw).
RunCounts run_cells(const MatrixSpec& spec, const std::vector<Cell>& cells, const RunOptions& options);

/// Directory of the cell files, and the files of one cell.
[[nodiscard]] std::filesystem::path cells_dir(const std::filesystem::path& out_dir);
[[nodiscard]] std::filesystem::path cell_json_path(const std::filesystem::path& out_dir, const std::string& id);
[[nodiscard]] std::filesystem::path cell_trace_path(const std::filesystem::path& out_dir, const std::string& id);
/// The cell's JSON when it is on disk, parses and carries spec's digest (a finished, current cell).
[[nodiscard]] std::optional<nlohmann::json> current_cell_json(const MatrixSpec& spec, const std::filesystem::path& out_dir,
                                                              const std::string& id);
/// Whether name is a temporary file of reports::temporary_path_for ("<file>.tmp-<pid>-<n>").
[[nodiscard]] bool is_temporary_file_name(std::string_view name);
/// Removes every temporary file under out_dir that an interrupted run left behind (cell files,
/// tables, plots); run only while holding the folder's OutputLock.
void remove_temporary_files(const std::filesystem::path& out_dir);
/// The shard manifest's file name: "shard-K-of-N.json".
[[nodiscard]] std::string shard_manifest_name(const Shard& shard);

}  // namespace quadfault::matrix
