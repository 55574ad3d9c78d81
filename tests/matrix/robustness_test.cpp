// The breaking points of the robustness curves (reports/matrix/include/quadfault/matrix/detail/robustness.hpp)
// on hand-made results whose verdicts are worked out below.
#include <gtest/gtest.h>

#include "quadfault/matrix/detail/robustness.hpp"

namespace quadfault::matrix {
namespace {

const std::string kScenario = "s", kParameter = "faults[0].mass_kg";

/// A completed cell of controller c at severity `value`, its SSE `sse` (% of the step) or, without
/// one, the given status.
CellResult swept_cell(const std::string& c, double value, std::optional<double> sse,
                      reports::MetricStatus status = reports::MetricStatus::not_applicable) {
  CellResult r;
  r.scenario = kScenario;
  r.controller = c;
  r.parameter = kParameter;
  r.value = value;
  r.outcome = "completed";
  r.metrics.sse_abs_pct = sse ? reports::Metric::of(*sse) : reports::Metric::missing(status);
  return r;
}

TEST(BreakingPoints, ACellThatCannotBeJudgedNeitherHoldsNorBreaksTheBand) {
  // Band 2 %. a: SSE n/a at 0.1 (no sample in the window), 1 % at 0.2, 3 % at 0.3 -> breaks at 0.3
  // (it said 0.1, "not_applicable"). b: n/a at every severity -> no breaking point, 3 of 3 undecided.
  // c: 1 % at 0.1, n/a at 0.2 -> no breaking point, 1 of 2 undecided. d: crashed at 0.2 -> 0.2.
  MatrixSpec spec;
  spec.scenarios.resize(1);
  spec.scenarios[0].name = kScenario;
  spec.scenarios[0].metric.band_pct = 2.0;
  spec.sweeps.push_back({kParameter, {0.1, 0.2, 0.3}, {}});
  for (const char* c : {"a", "b", "c", "d"}) spec.controllers.push_back({c, c, {}, std::nullopt});
  std::vector<CellResult> results = {swept_cell("a", 0.1, std::nullopt), swept_cell("a", 0.2, 1.0), swept_cell("a", 0.3, 3.0),
                                     swept_cell("b", 0.1, std::nullopt), swept_cell("b", 0.2, std::nullopt), swept_cell("b", 0.3, std::nullopt),
                                     swept_cell("c", 0.1, 1.0),          swept_cell("c", 0.2, std::nullopt),
                                     swept_cell("d", 0.1, 1.0),          swept_cell("d", 0.2, std::nullopt, reports::MetricStatus::flight_aborted)};
  results.back().outcome = "crashed";
  const std::vector<RobustnessCurve> curves = robustness_curves(spec, results);
  ASSERT_EQ(curves.size(), 1u);
  const std::vector<BreakingPoint>& bp = curves[0].breaking_points;
  ASSERT_EQ(bp.size(), 4u);
  EXPECT_EQ(bp[0].value, 0.3);
  EXPECT_EQ(bp[0].why, "SSE 3.00 % > 2.00 % band");
  EXPECT_EQ(bp[0].undecided, 1);
  EXPECT_FALSE(bp[1].value.has_value());
  EXPECT_EQ(bp[1].undecided, 3);
  EXPECT_EQ(bp[1].severities, 3);
  EXPECT_EQ(bp[1].why, "SSE not_applicable");
  EXPECT_FALSE(bp[2].value.has_value());
  EXPECT_EQ(bp[2].undecided, 1);
  EXPECT_EQ(bp[2].severities, 2);
  EXPECT_EQ(bp[3].value, 0.2);
  EXPECT_EQ(bp[3].why, "crashed");
  // As breaking_points.md gives them: the severity, said to be the first judged when a cell before
  // could not be, and the undecided counts (L10: "0.001 | not_applicable" read as a break).
  EXPECT_EQ(breaking_point_text(bp[0]), "0.3 (1 of 3 cells could not be judged)");
  EXPECT_EQ(breaking_point_text(bp[1]), "undecided (no cell could be judged)");
  EXPECT_EQ(breaking_point_text(bp[2]), "none where judged (1 of 2 cells could not be judged)");
  EXPECT_EQ(breaking_point_text(bp[3]), "0.2");
}

}  // namespace
}  // namespace quadfault::matrix
