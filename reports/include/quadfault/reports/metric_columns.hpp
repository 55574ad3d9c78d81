#pragma once
// The metrics as table columns: one list (kMetricColumns, made from metric_list.hpp) names, orders,
// formats and computes them for compute_metrics and the Markdown, CSV and JSON writers, so they
// cannot drift apart.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports {

namespace detail {
struct MetricInput;  // what a computation reads: the flight, its spec, the axis series (src/metrics/metric_input.hpp)
}  // namespace detail

/// One metric, defined in its own file of reports/src/metrics/ as `metric_definitions::<key>`.
struct MetricDefinition {
  std::string_view title;    ///< Markdown header: "Settling (s)"
  int decimals;              ///< Markdown decimals
  std::string_view unit;     ///< as reports/SCHEMA.md states it: "s", "% of \\|step\\|", "m"
  std::string_view meaning;  ///< what it measures, one line (SCHEMA.md's metric table)
  bool in_summary;           ///< a column of the summary tables (summary.md, results.md)
  /// The study it applies to when it is in the spec's unit (the _m / _mps pairs); none: every study.
  /// For the other study the metric is not_applicable.
  std::optional<faults::MeasuredQuantity> only_for;
  /// What decides it: the trace on the spec's axis (computed on a completed flight with a finite
  /// trace, flight_aborted otherwise), or the crash (computed on a crashed flight only, by
  /// measure_impact; flight_aborted for another aborted flight, not_applicable for a completed one).
  enum class Source { trace, crash } source;
  /// The computation, in the spec's unit (m, or m/s for a velocity study).
  Metric (*compute)(const detail::MetricInput& in);

  [[nodiscard]] constexpr bool applies_to(faults::MeasuredQuantity quantity) const noexcept {
    return !only_for || *only_for == quantity;
  }
};

/// The definitions, one per line of QUADFAULT_FLIGHT_METRICS.
namespace metric_definitions {
#define QUADFAULT_METRIC_DECLARATION(key) extern const MetricDefinition key;
QUADFAULT_FLIGHT_METRICS(QUADFAULT_METRIC_DECLARATION)
#undef QUADFAULT_METRIC_DECLARATION
}  // namespace metric_definitions

struct MetricColumn {
  std::string_view key;  ///< CSV column / JSON key, stable: "settling_time_s" (also for velocity)
  Metric FlightMetrics::*member;
  const MetricDefinition* definition;
};

/// Every metric of FlightMetrics, in table order: the one list every output (Markdown, CSV, JSON,
/// the summaries, gates' metric names, "aborted" and "n/a" for every metric) and compute_metrics
/// are generated from; tests/reports/schema_test.cpp checks that reports/SCHEMA.md's metric table
/// says the same.
#define QUADFAULT_METRIC_COLUMN(key) MetricColumn{#key, &FlightMetrics::key, &metric_definitions::key},
inline constexpr std::array kMetricColumns{QUADFAULT_FLIGHT_METRICS(QUADFAULT_METRIC_COLUMN)};
#undef QUADFAULT_METRIC_COLUMN

/// The column of `key`; throws std::invalid_argument for an unknown key.
[[nodiscard]] const MetricColumn& metric_column(std::string_view key);

/// Markdown cell: the value with the column's decimals, or the status in words ("never settled",
/// "never reached", "aborted", "n/a").
[[nodiscard]] std::string markdown_cell(const Metric& metric, int decimals);
/// CSV value cell: the value with kMachineDecimals decimals, empty when there is none.
[[nodiscard]] std::string csv_value(const Metric& metric);
/// JSON: {"value": number rounded by round_for_machines or null, "status": to_string(status)}.
[[nodiscard]] nlohmann::ordered_json metric_json(const Metric& metric);

/// Headers and cells for a chosen subset of columns (in the given order), for tables that put their
/// own key columns in front. CSV gets two columns per metric: "<key>" and "<key>_status".
[[nodiscard]] std::vector<std::string> markdown_headers(const std::vector<std::string_view>& keys);
[[nodiscard]] std::vector<std::string> markdown_cells(const FlightMetrics& m, const std::vector<std::string_view>& keys);
[[nodiscard]] std::vector<std::string> csv_headers(const std::vector<std::string_view>& keys);
[[nodiscard]] std::vector<std::string> csv_cells(const FlightMetrics& m, const std::vector<std::string_view>& keys);
/// {"<key>": metric_json(...), ...} for every column of kMetricColumns.
[[nodiscard]] nlohmann::ordered_json metrics_json(const FlightMetrics& m);

/// Every key of kMetricColumns, in order.
[[nodiscard]] std::vector<std::string_view> all_metric_keys();
/// The keys that apply to a study of `quantity` (MetricColumn::only_for), in order.
[[nodiscard]] std::vector<std::string_view> metric_keys_for(faults::MeasuredQuantity quantity);
/// The keys of the summary tables (MetricColumn::in_summary), in order.
[[nodiscard]] std::vector<std::string_view> summary_metric_keys();

}  // namespace quadfault::reports
