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
  /// Markdown header when the spec measures velocity, for the columns in m ("RMSE (m/s)");
  /// none when the header is the same for both quantities.
  std::optional<std::string_view> velocity_title;

  /// The Markdown header for a spec measuring `quantity`.
  [[nodiscard]] constexpr std::string_view title_for(MeasuredQuantity quantity) const noexcept {
    return quantity == MeasuredQuantity::velocity && velocity_title ? *velocity_title : title;
  }
};

/// Every metric of FlightMetrics, in table order.
inline constexpr std::array<MetricColumn, 10> kMetricColumns{{
    {"settling_time_s", "Settling (s)", 2, &FlightMetrics::settling_time_s, std::nullopt},
    {"recovery_time_s", "Recovery (s)", 2, &FlightMetrics::recovery_time_s, std::nullopt},
    {"sse_abs_pct", "SSE (%)", 2, &FlightMetrics::sse_abs_pct, std::nullopt},
    {"sse_signed_pct", "Signed SSE (%)", 2, &FlightMetrics::sse_signed_pct, std::nullopt},
    {"overshoot_pct", "Overshoot (%)", 1, &FlightMetrics::overshoot_pct, std::nullopt},
    {"rise_time_s", "Rise 10-90 (s)", 2, &FlightMetrics::rise_time_s, std::nullopt},
    {"rmse_m", "RMSE (m)", 4, &FlightMetrics::rmse_m, "RMSE (m/s)"},
    {"rmse_after_fault_m", "RMSE after fault (m)", 4, &FlightMetrics::rmse_after_fault_m, "RMSE after fault (m/s)"},
    {"peak_deviation_after_fault_m", "Peak dev. (m)", 4, &FlightMetrics::peak_deviation_after_fault_m, "Peak dev. (m/s)"},
    {"peak_deviation_after_fault_pct", "Peak dev. (%)", 1, &FlightMetrics::peak_deviation_after_fault_pct, std::nullopt},
}};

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
/// The same headers for a spec measuring `quantity` (MetricColumn::title_for: "RMSE (m/s)").
[[nodiscard]] std::vector<std::string> markdown_headers(const std::vector<std::string_view>& keys, MeasuredQuantity quantity);
[[nodiscard]] std::vector<std::string> markdown_cells(const FlightMetrics& m, const std::vector<std::string_view>& keys);
[[nodiscard]] std::vector<std::string> csv_headers(const std::vector<std::string_view>& keys);
[[nodiscard]] std::vector<std::string> csv_cells(const FlightMetrics& m, const std::vector<std::string_view>& keys);
/// {"<key>": metric_json(...), ...} for every column of kMetricColumns.
[[nodiscard]] nlohmann::ordered_json metrics_json(const FlightMetrics& m);

/// Every key of kMetricColumns, in order.
[[nodiscard]] std::vector<std::string_view> all_metric_keys();

}  // namespace quadfault::reports
