#include "quadfault/matrix/detail/robustness.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "quadfault/faults/fields.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::matrix {

namespace {

/// Whether a cell holds the band, breaks it (and why), or cannot tell: a completed flight whose SSE
/// has no value (not_applicable: no sample in its window) neither holds nor breaks it.
struct BandVerdict {
  enum class Kind { holds, breaks, undecided } kind = Kind::holds;
  std::string why;
};

BandVerdict band_verdict(const CellResult& r, double band_pct) {
  if (r.outcome != "completed") return {BandVerdict::Kind::breaks, r.outcome};
  const auto& sse = r.metrics.sse_abs_pct;
  if (sse.status() == reports::MetricStatus::flight_aborted) return {BandVerdict::Kind::breaks, "flight_aborted"};
  if (!sse.ok()) return {BandVerdict::Kind::undecided, fmt::format("SSE {}", reports::to_string(sse.status()))};
  if (*sse.value() > band_pct)
    return {BandVerdict::Kind::breaks, fmt::format("SSE {:.2f} % > {:.2f} % band", *sse.value(), band_pct)};
  return {};
}

}  // namespace

std::string breaking_point_text(const BreakingPoint& bp) {
  const std::string judged = fmt::format("{} of {} cells could not be judged", bp.undecided, bp.severities);
  if (bp.value) return faults::number_text(*bp.value) + (bp.undecided == 0 ? "" : " (" + judged + ")");
  if (bp.undecided == 0) return "none (held the band)";
  if (bp.undecided == bp.severities) return "undecided (no cell could be judged)";
  return "none where judged (" + judged + ")";
}

std::vector<RobustnessCurve> robustness_curves(const MatrixSpec& spec, const std::vector<CellResult>& results) {
  std::vector<RobustnessCurve> curves;
  for (const faults::Scenario& scenario : spec.scenarios) {
    for (const Sweep& sweep : spec.sweeps) {
      // Two sweeps of one parameter name on different scenarios make one curve each, not two each.
      if (!sweep.scenarios.empty() &&
          std::find(sweep.scenarios.begin(), sweep.scenarios.end(), scenario.name) == sweep.scenarios.end())
        continue;
      RobustnessCurve curve;
      curve.scenario = scenario.name;
      curve.parameter = sweep.parameter;
      curve.band_pct = scenario.metric.band_pct;
      curve.table.header = {"Controller", sweep.parameter, "Outcome", "SSE (%)", "Recovery (s)", "Peak dev. (%)"};
      for (const ControllerVariant& controller : spec.controllers) {
        BreakingPoint bp{scenario.name, controller.name, sweep.parameter, std::nullopt, "", 0, 0};
        for (const CellResult& r : results) {
          if (r.scenario != scenario.name || r.controller != controller.name || r.parameter != sweep.parameter) continue;
          curve.table.add_row({controller.name, faults::number_text(r.value), r.outcome,
                               reports::markdown_cell(r.metrics.sse_abs_pct, 2),
                               reports::markdown_cell(r.metrics.recovery_time_s, 2),
                               reports::markdown_cell(r.metrics.peak_deviation_after_fault_pct, 1)});
          ++bp.severities;
          const BandVerdict verdict = band_verdict(r, curve.band_pct);
          if (verdict.kind == BandVerdict::Kind::undecided) {
            if (++bp.undecided == 1 && !bp.value) bp.why = verdict.why;
          } else if (verdict.kind == BandVerdict::Kind::breaks && !bp.value) {
            bp.value = r.value;
            bp.why = verdict.why;
          }
        }
        curve.breaking_points.push_back(bp);
      }
      if (!curve.table.rows.empty()) curves.push_back(std::move(curve));
    }
  }
  return curves;
}

}  // namespace quadfault::matrix
