#pragma once
// The metrics as table columns: one list (kMetricColumns) names, orders and formats them for the
// Markdown, CSV and JSON writers, so the three formats cannot drift apart.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports {

struct MetricColumn {
  std::string_view key;    ///< CSV column / JSON key, stable: "settling_time_s" (also for velocity)
  std::string_view title;  ///< Markdown header: "Settling (s)"
  int decimals;            ///< Markdown decimals
  Metric FlightMetrics::*member;
  std::string_view unit;     ///< as reports/SCHEMA.md states it: "s", "% of \\|step\\|", "m"
  std::string_view meaning;  ///< what it measures, one line (SCHEMA.md's metric table; metrics.hpp defines it)
  bool in_summary;           ///< a column of the summary tables (summary.md, results.md)
  /// The study it applies to when it is in the spec's unit (the _m / _mps pairs); none: every study.
  std::optional<faults::MeasuredQuantity> only_for = std::nullopt;
};

/// Every metric of FlightMetrics, in table order: the one list every output (Markdown, CSV, JSON,
/// the summaries, gates' metric names, "aborted" and "n/a" for every metric) is generated from;
/// tests/reports/schema_test.cpp checks that reports/SCHEMA.md's metric table says the same.
inline constexpr auto kMetricColumns = std::to_array<MetricColumn>({
    {"settling_time_s", "Settling (s)", 2, &FlightMetrics::settling_time_s, "s",
     "from the step until the response enters the band and stays there up to the fault onset (or the end)", true},
    {"recovery_time_s", "Recovery (s)", 2, &FlightMetrics::recovery_time_s, "s",
     "from the fault onset until it enters the band and stays there to the end", true},
    {"sse_abs_pct", "SSE (%)", 2, &FlightMetrics::sse_abs_pct, "% of \\|step\\|",
     "time average of \\|y - target\\| over the final window", true},
    {"sse_signed_pct", "Signed SSE (%)", 2, &FlightMetrics::sse_signed_pct, "% of step",
     "time average of (y - target) / step over the final window: negative means short of the target", false},
    {"overshoot_pct", "Overshoot (%)", 1, &FlightMetrics::overshoot_pct, "% of \\|step\\|",
     "largest excursion past the target before the fault", true},
    {"rise_time_s", "Rise 10-90 (s)", 2, &FlightMetrics::rise_time_s, "s",
     "10 % to 90 % of the step, before the fault", false},
    {"vibration_m", "Vibration (m)", 4, &FlightMetrics::vibration_m, "m",
     "RMS of y - target about its mean over the final window (position studies)", false, faults::MeasuredQuantity::position},
    {"vibration_mps", "Vibration (m/s)", 4, &FlightMetrics::vibration_mps, "m/s",
     "the same for a velocity study", false, faults::MeasuredQuantity::velocity},
    {"rmse_m", "RMSE (m)", 4, &FlightMetrics::rmse_m, "m", "RMS of y - reference over the whole flight (position studies)", false, faults::MeasuredQuantity::position},
    {"rmse_mps", "RMSE (m/s)", 4, &FlightMetrics::rmse_mps, "m/s", "the same for a velocity study", false, faults::MeasuredQuantity::velocity},
    {"rmse_after_fault_m", "RMSE after fault (m)", 4, &FlightMetrics::rmse_after_fault_m, "m",
     "RMS of y - reference from the fault onset on (position studies)", false, faults::MeasuredQuantity::position},
    {"rmse_after_fault_mps", "RMSE after fault (m/s)", 4, &FlightMetrics::rmse_after_fault_mps, "m/s",
     "the same for a velocity study", false, faults::MeasuredQuantity::velocity},
    {"peak_deviation_after_fault_m", "Peak dev. (m)", 4, &FlightMetrics::peak_deviation_after_fault_m, "m",
     "largest \\|y - reference\\| from the fault onset on (position studies)", false, faults::MeasuredQuantity::position},
    {"peak_deviation_after_fault_mps", "Peak dev. (m/s)", 4, &FlightMetrics::peak_deviation_after_fault_mps, "m/s",
     "the same for a velocity study", false, faults::MeasuredQuantity::velocity},
    {"peak_deviation_after_fault_pct", "Peak dev. (%)", 1, &FlightMetrics::peak_deviation_after_fault_pct,
     "% of \\|step\\|", "the same in % of the step", true},
    {"impact_speed_mps", "Impact (m/s)", 2, &FlightMetrics::impact_speed_mps, "m/s",
     "a crashed flight's descent speed when it touched the ground", false},
    {"time_to_impact_s", "Time to impact (s)", 2, &FlightMetrics::time_to_impact_s, "s",
     "a crashed flight's impact time minus the first fault's onset", false},
});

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
