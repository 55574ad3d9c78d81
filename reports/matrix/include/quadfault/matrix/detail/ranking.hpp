#pragma once
// Ranking of the controllers of a matrix, per metric, over every variant (scenario x sweep point x
// seed) and per fault family (the type of a scenario's first fault, "none" without one).
//
// Rule, per variant and metric (lower is better for every ranked metric): the controllers with a
// value take ranks 1, 2, ... in ascending order, ties sharing the mean of their ranks; those without
// one (aborted, never settled, n/a) share the ranks after them. A variant in which no controller has
// a value is not counted. A controller's score is its mean rank over the counted variants; "best" is
// how often its value was the smallest (ties included); the mean value is over its valued variants.
// Internal (detail/): the matrix's outputs (aggregate.cpp).
#include <map>
#include <string>
#include <vector>

#include "quadfault/matrix/cell_result.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/reports/table.hpp"

namespace quadfault::matrix {

/// The metrics the ranking reports, in output order.
[[nodiscard]] const std::vector<std::string>& ranked_metric_keys();

struct RankingEntry {
  std::string controller;
  double mean_rank = 0.0;
  int best = 0;          ///< variants where its value was the smallest
  int valued = 0;        ///< variants where it had a value
  int variants = 0;      ///< variants counted
  double mean_value = 0.0;  ///< over the valued variants (0 when valued == 0; say so in output)
};

struct Ranking {
  std::string metric_key;
  std::string family;  ///< "all" or a fault type
  std::vector<RankingEntry> entries;  ///< by mean rank, then name
  /// Why the flights of the variants not counted (no controller had a value) have none: flights
  /// per status. It says what an empty table means ("not_applicable" everywhere: the metric is not
  /// one of these studies'; "never_settled": nobody settled).
  std::map<reports::MetricStatus, int> uncounted_statuses;
};

/// Every metric x (all, each family in first-appearance order). Cells and results are matched by id.
[[nodiscard]] std::vector<Ranking> rank_controllers(const std::vector<Cell>& cells,
                                                    const std::vector<CellResult>& results);

/// One Markdown table per metric: a row per controller, columns "all" and each family, each cell
/// "mean rank (mean value)"; a metric no flight has a value of gets a sentence counting why instead.
[[nodiscard]] std::string ranking_markdown(const std::vector<Ranking>& rankings);
/// metric, family, controller, mean_rank, best, valued, variants, mean_value (empty when none).
[[nodiscard]] reports::Table ranking_csv(const std::vector<Ranking>& rankings);

}  // namespace quadfault::matrix
