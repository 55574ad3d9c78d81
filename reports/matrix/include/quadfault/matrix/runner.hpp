#pragma once
// Runs a matrix's cells on worker threads, writing each cell's files atomically as it finishes:
// an interrupted run resumes by skipping cells whose file holds the same matrix digest.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadfault/matrix/cell_result.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/plant/trace.hpp"

namespace quadfault::matrix {

/// Slice K of N (1-based K): the cells whose index % N == K - 1.
struct Shard {
  int index = 1;
  int count = 1;
};
/// Parses "K/N"; throws std::invalid_argument naming where the text came from and the text
/// ("--shard '0/4': need 1 <= K <= N").
[[nodiscard]] Shard parse_shard(const std::string& text, std::string_view source = "--shard");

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

/// A file under OUT/cells that is not what the runner wrote (a truncated or garbled trace, a cell
/// file with a malformed field): bad input (exit 2). The message names the file, the line, the field
/// and the value, and says how to fly the cell again.
class CorruptCellFile : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs the selected cells; writes OUT/cells/<id>.json (and <id>.trace.csv when the matrix stores
/// traces) and, for a shard, OUT/shard-K-of-N.json listing its cell ids. Every finished cell it
/// would skip is read first (read_finished_cell), so a corrupt one stops the run before anything is
/// flown or written. Throws CorruptCellFile for such a cell, OutputUnusable when the cells folder
/// or a shard's manifest could not be written (found before flying), std::runtime_error if an
/// output cannot be written all the same (cells that fail to fly do not throw).
RunCounts run_cells(const MatrixSpec& spec, const std::vector<Cell>& cells, const RunOptions& options);

/// Directory of the cell files, and the files of one cell.
[[nodiscard]] std::filesystem::path cells_dir(const std::filesystem::path& out_dir);
/// Creates cells_dir(out_dir) if needed; throws OutputUnusable (output_lock.hpp) when it cannot, or
/// when this process cannot create a file in it.
void create_cells_dir(const std::filesystem::path& out_dir);
[[nodiscard]] std::filesystem::path cell_json_path(const std::filesystem::path& out_dir, const std::string& id);
[[nodiscard]] std::filesystem::path cell_trace_path(const std::filesystem::path& out_dir, const std::string& id);
/// The cell's JSON when it is on disk, parses and carries spec's digest (a finished, current cell).
[[nodiscard]] std::optional<nlohmann::json> current_cell_json(const MatrixSpec& spec, const std::filesystem::path& out_dir,
                                                              const std::string& id);
/// The result in the cell's current file (nullopt when there is none: see current_cell_json), with
/// its stored trace checked when the matrix stores traces (read_cell_trace). Throws CorruptCellFile,
/// also when the file's identity (scenario, controller, variant, sweep point, seed, has_paper)
/// is not the cell's.
[[nodiscard]] std::optional<CellResult> read_finished_cell(const MatrixSpec& spec, const std::filesystem::path& out_dir,
                                                           const Cell& cell);
/// The stored trace of the cell whose result is `result`. Throws CorruptCellFile when the file is
/// missing, is not a trace (plant::TraceCsvError's located message) or holds other samples than the
/// cell file records (its sample count and last sample time: a file cut after a whole row).
[[nodiscard]] plant::FlightResult read_cell_trace(const std::filesystem::path& out_dir, const CellResult& result);
/// Whether name is a temporary file of reports::temporary_path_for ("<file>.tmp-<pid>-<n>").
[[nodiscard]] bool is_temporary_file_name(std::string_view name);
/// Removes every temporary file under out_dir that an interrupted run left behind (cell files,
/// tables, plots); run only while holding the folder's OutputLock. Leaves alone the files of a
/// process that still runs (the pid in the name), the sub-folders that hold a lock of their own
/// (another run's output folder) and the sub-folders it may not read.
void remove_temporary_files(const std::filesystem::path& out_dir);
/// The shard manifest's file name: "shard-K-of-N.json".
[[nodiscard]] std::string shard_manifest_name(const Shard& shard);

}  // namespace quadfault::matrix
