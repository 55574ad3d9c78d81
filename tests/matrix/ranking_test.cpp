// The controller ranking of the matrix outputs (reports/matrix/include/quadfault/matrix/detail/ranking.hpp)
// on hand-made cells whose ranks are worked out below.
#include <gtest/gtest.h>

#include "quadfault/matrix/detail/ranking.hpp"

namespace quadfault::matrix {
namespace {

CellResult result(const std::string& variant, const std::string& controller, std::optional<double> sse) {
  CellResult r;
  r.variant_id = variant;
  r.controller = controller;
  r.id = variant + "~" + controller;
  r.metrics.sse_abs_pct = sse ? reports::Metric::of(*sse) : reports::Metric::missing(reports::MetricStatus::flight_aborted);
  return r;
}

Cell cell(const std::string& variant, const std::string& controller, faults::FaultSpec fault) {
  Cell c;
  c.id = variant + "~" + controller;
  c.variant_id = variant;
  c.controller = controller;
  c.flown.faults.push_back(std::move(fault));
  return c;
}

TEST(Ranking, MeanRanksWithTiesAndMissingValuesPerFamily) {
  // Variant A (payload_step): a 1, b 2, c aborted -> ranks a 1, b 2, c 3.
  // Variant B (rotor_damage): a 3, b 3, c 1      -> ranks c 1, a and b share 2.5.
  // All: a (1 + 2.5) / 2 = 1.75, c (3 + 1) / 2 = 2, b (2 + 2.5) / 2 = 2.25; best: a 1, c 1, b 0;
  // mean values over the valued variants: a 2, c 1, b 2.5.
  std::vector<Cell> cells;
  std::vector<CellResult> results;
  for (const char* c : {"a", "b", "c"}) cells.push_back(cell("A", c, faults::PayloadStepParams{}));
  for (const char* c : {"a", "b", "c"}) cells.push_back(cell("B", c, faults::RotorDamageParams{}));
  results = {result("A", "a", 1.0), result("A", "b", 2.0), result("A", "c", std::nullopt),
             result("B", "a", 3.0), result("B", "b", 3.0), result("B", "c", 1.0)};
  const std::vector<Ranking> rankings = rank_controllers(cells, results);
  // 5 metrics (SSE, settling, recovery, RMSE in m and in m/s) x (all, payload_step, rotor_damage).
  ASSERT_EQ(rankings.size(), 15u);
  const Ranking& all = rankings[0];
  EXPECT_EQ(all.metric_key, "sse_abs_pct");
  EXPECT_EQ(all.family, "all");
  ASSERT_EQ(all.entries.size(), 3u);
  EXPECT_EQ(all.entries[0].controller, "a");
  EXPECT_DOUBLE_EQ(all.entries[0].mean_rank, 1.75);
  EXPECT_EQ(all.entries[0].best, 1);
  EXPECT_DOUBLE_EQ(all.entries[0].mean_value, 2.0);
  EXPECT_EQ(all.entries[1].controller, "c");
  EXPECT_DOUBLE_EQ(all.entries[1].mean_rank, 2.0);
  EXPECT_EQ(all.entries[1].valued, 1);
  EXPECT_EQ(all.entries[1].variants, 2);
  EXPECT_EQ(all.entries[2].controller, "b");
  EXPECT_DOUBLE_EQ(all.entries[2].mean_rank, 2.25);
  EXPECT_EQ(all.entries[2].best, 0);
  EXPECT_EQ(rankings[1].family, "payload_step");
  EXPECT_EQ(rankings[1].entries[2].controller, "c");
  EXPECT_DOUBLE_EQ(rankings[1].entries[2].mean_rank, 3.0);
  EXPECT_EQ(rankings[2].family, "rotor_damage");
  EXPECT_EQ(rankings[2].entries[0].controller, "c");
  // Settling time is not_applicable (default Metric) everywhere: no variant counts, no entry.
  EXPECT_EQ(rankings[3].metric_key, "settling_time_s");
  EXPECT_TRUE(rankings[3].entries.empty());
  EXPECT_EQ(rankings[3].uncounted_statuses, (std::map<reports::MetricStatus, int>{{reports::MetricStatus::not_applicable, 6}}));
  const std::string md = ranking_markdown(rankings);
  // An empty table would read as "no controller"; the sentence says why (6 flights, none applicable).
  EXPECT_NE(md.find("## Settling (s)\n\nNo flight has a value: 6 not_applicable.\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | 1.75 (2.00) | 1.00 (1.00) | 2.50 (3.00) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c | 2.00 (1.00) | 3.00 (none) | 1.00 (1.00) |"), std::string::npos) << md;
  const std::string csv = reports::to_csv(ranking_csv(rankings));
  EXPECT_NE(csv.find("sse_abs_pct,all,a,1.7500,1,2,2,2.000000"), std::string::npos) << csv;
}

TEST(Ranking, AVariantWithoutAnyValueIsCountedInTheSentenceNotTheRanks) {
  // Variant A: a 1, b 2 -> ranks a 1, b 2. Variant B: neither settled (never_settled) -> not counted,
  // so a's mean rank stays 1 and b's 2; the two flights of B are counted in uncounted_statuses.
  std::vector<Cell> cells;
  std::vector<CellResult> results;
  for (const char* c : {"a", "b"}) cells.push_back(cell("A", c, faults::PayloadStepParams{}));
  for (const char* c : {"a", "b"}) cells.push_back(cell("B", c, faults::PayloadStepParams{}));
  results = {result("A", "a", 1.0), result("A", "b", 2.0), result("B", "a", std::nullopt), result("B", "b", std::nullopt)};
  for (CellResult& r : results)
    if (r.variant_id == "B") r.metrics.sse_abs_pct = reports::Metric::missing(reports::MetricStatus::never_settled);
  const std::vector<Ranking> rankings = rank_controllers(cells, results);
  ASSERT_EQ(rankings[0].entries.size(), 2u);
  EXPECT_DOUBLE_EQ(rankings[0].entries[0].mean_rank, 1.0);
  EXPECT_EQ(rankings[0].entries[0].variants, 1);
  EXPECT_EQ(rankings[0].uncounted_statuses, (std::map<reports::MetricStatus, int>{{reports::MetricStatus::never_settled, 2}}));
  const std::string md = ranking_markdown(rankings);
  EXPECT_NE(md.find("| a | 1.00 (1.00) | 1.00 (1.00) |"), std::string::npos) << md;
}

}  // namespace
}  // namespace quadfault::matrix
