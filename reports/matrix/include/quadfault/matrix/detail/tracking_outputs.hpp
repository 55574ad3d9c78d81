#pragma once
// The tracking outputs of a matrix (issue 14), written only when some cell carries tracking metrics
// (trajectory studies, or a paired matrix), so matrices without them write exactly what they did:
//   tracking/cells.md|csv   every cell's tracking metrics and its paired fault-induced figures,
//   tracking/seeds.md|csv   per study point and controller, across seeds: mean, standard deviation,
//                           worst case and CVaR at 0.5 of the 3D RMSE and of the fault-induced RMSE,
//                           and the failure rate,
//   tracking/<variant>.svg|png  the path in the horizontal plane per controller against the
//                           reference, the altitude and the tracking error against time with the
//                           fault onset (first seed of each study point; needs stored traces).
// Internal (detail/): the matrix's outputs (aggregate.cpp).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "quadfault/matrix/cell_result.hpp"
#include "quadfault/matrix/matrix_spec.hpp"

namespace quadfault::matrix {

/// Statistics of one metric over the seeds of a study point (values of completed flights only).
struct SeedAggregate {
  int count = 0;               ///< values aggregated
  double mean = 0.0;
  double std_dev = 0.0;        ///< population standard deviation (divides by count)
  double worst = 0.0;          ///< the largest value
  double cvar_50 = 0.0;        ///< mean of the worst ceil(count / 2) values (safe-control-gym's worst_case_rmse_at_0.5)
};

/// The aggregate of values (empty: count 0, the rest 0).
[[nodiscard]] SeedAggregate aggregate_seeds(std::vector<double> values);

/// Writes the files above, the path plots on up to `threads` threads (0: the machine's cores);
/// returns the index lines (empty when no cell has tracking metrics).
[[nodiscard]] std::string write_tracking_outputs(const MatrixSpec& spec, const std::vector<CellResult>& results,
                                                 const std::filesystem::path& out_dir, int threads);

/// Why write_tracking_outputs could not write its fixed files under out_dir (reports::why_unwritable
/// for each), found before anything is flown; nullopt when it can.
[[nodiscard]] std::optional<std::string> why_tracking_unwritable(const std::filesystem::path& out_dir);

}  // namespace quadfault::matrix
