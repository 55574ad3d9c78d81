#pragma once
// Robustness curves: for a sweep, each controller's metric against the swept severity, and the
// breaking point: the first severity (in sweep order) at which the controller leaves the settling
// band (steady-state error above the scenario's band) or its flight does not complete.
// Internal (detail/): the matrix's outputs (aggregate.cpp).
#include <optional>
#include <string>
#include <vector>

#include "quadfault/matrix/cell_result.hpp"
#include "quadfault/reports/table.hpp"

namespace quadfault::matrix {

struct BreakingPoint {
  std::string scenario, controller, parameter;
  std::optional<double> value;  ///< none: held the band at every swept severity it could be judged at
  std::string why;              ///< "SSE 3.10 % > 2.00 % band", "diverged", ...; without a value, why
                                ///< the first undecided severity could not be judged ("SSE not_applicable")
  int severities = 0;           ///< cells of the curve (swept values x seeds)
  int undecided = 0;            ///< of them, completed flights whose SSE has no value: neither held nor broke
};

struct RobustnessCurve {
  std::string scenario, parameter;
  double band_pct = 2.0;
  reports::Table table;  ///< Controller | <parameter> | Outcome | SSE (%) | Recovery (s) | Peak dev. (%)
  std::vector<BreakingPoint> breaking_points;  ///< one per controller, in matrix order
};

/// The breaking point as breaking_points.md|csv give it: the severity, "none (held the band)", or,
/// when cells of the curve could not be judged, how many ("0.3 (1 of 3 cells could not be judged)",
/// "none where judged (...)", "undecided (no cell could be judged)").
[[nodiscard]] std::string breaking_point_text(const BreakingPoint& bp);

/// One curve per (scenario, swept parameter), in matrix order.
[[nodiscard]] std::vector<RobustnessCurve> robustness_curves(const MatrixSpec& spec, const std::vector<CellResult>& results);

}  // namespace quadfault::matrix
