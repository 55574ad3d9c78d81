#pragma once
// From the cell files to the outputs: results table (CSV, JSON, Markdown), the comparison report of
// the paper's claims, robustness curves, gates and JUnit XML. A pure function of the cell files and
// the matrix, so single, resumed and merged runs write identical bytes.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "quadfault/matrix/cell_result.hpp"
#include "quadfault/matrix/gates.hpp"

namespace quadfault::matrix {

/// Reads every cell's file from OUT/cells; throws std::runtime_error listing missing or stale cells.
[[nodiscard]] std::vector<CellResult> read_cell_results(const MatrixSpec& spec, const std::vector<Cell>& cells,
                                                        const std::filesystem::path& out_dir);

struct AggregateSummary {
  std::vector<GateResult> gates;
  bool all_gates_hold = true;
  std::string summary_markdown;  ///< the paper-style summary table (OUT/summary.md holds it, or a sentence
                                 ///< when it has no rows)
  std::size_t summary_rows = 0;  ///< its rows: 0 when the matrix has no paper study (print nothing then)
};

/// Throws OutputUnusable (output_lock.hpp) naming the path and why, when write_outputs could not
/// write one of the fixed files it writes for this matrix under out_dir: a folder where the file
/// goes, a file where one of its folders goes, a folder this process cannot write in, another
/// user's file in a sticky folder. Checked before anything is flown, so that such a folder is bad
/// input (exit 2), not a late failure.
void check_outputs_writable(const MatrixSpec& spec, const std::filesystem::path& out_dir);

/// Throws OutputUnusable when out_dir holds another matrix's outputs (its results.json or a shard
/// manifest names another matrix): this run would leave that matrix's report, traces and cells
/// beside its own. Checked before anything is flown (run, shard or merge).
void check_no_other_matrix(const MatrixSpec& spec, const std::filesystem::path& out_dir);

/// Writes OUT/results.{csv,json,md}, OUT/summary.md, OUT/claims.md, OUT/gates.md, OUT/junit.xml,
/// OUT/robustness/*, OUT/index.md (and per-scenario plots when traces are stored). The plots are
/// drawn on up to `threads` threads (0: the machine's cores); the bytes do not depend on it. Then
/// removes the cells' traces an earlier version of the matrix stored when this one stores none.
AggregateSummary write_outputs(const MatrixSpec& spec, const std::vector<Cell>& cells,
                               const std::vector<CellResult>& results, const std::filesystem::path& out_dir,
                               int threads = 0);

}  // namespace quadfault::matrix
