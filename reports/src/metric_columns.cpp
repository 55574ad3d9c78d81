#include "quadfault/reports/metric_columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::reports {

const MetricColumn& metric_column(std::string_view key) {
  const auto* it = std::find_if(kMetricColumns.begin(), kMetricColumns.end(),
                                [key](const MetricColumn& c) { return c.key == key; });
  if (it == kMetricColumns.end()) throw std::invalid_argument(fmt::format("unknown metric column '{}'", key));
  return *it;
}

std::string markdown_cell(const Metric& metric, int decimals) {
  switch (metric.status()) {
    case MetricStatus::ok: return format_fixed(*metric.value(), decimals);
    case MetricStatus::never_settled: return "never settled";
    case MetricStatus::never_reached: return "never reached";
    case MetricStatus::flight_aborted: return "aborted";
    case MetricStatus::not_applicable: return "n/a";
  }
  return "?";
}

std::string csv_value(const Metric& metric) {
  return metric.ok() ? format_fixed(*metric.value(), kMachineDecimals) : std::string();
}

nlohmann::ordered_json metric_json(const Metric& metric) {
  nlohmann::ordered_json j;
  j["value"] = metric.ok() ? nlohmann::ordered_json(round_for_machines(*metric.value())) : nlohmann::ordered_json();
  j["status"] = to_string(metric.status());
  return j;
}

std::vector<std::string> markdown_headers(const std::vector<std::string_view>& keys) {
  std::vector<std::string> out;
  for (const std::string_view key : keys) out.emplace_back(metric_column(key).definition->title);
  return out;
}

std::vector<std::string> markdown_cells(const FlightMetrics& m, const std::vector<std::string_view>& keys) {
  std::vector<std::string> out;
  for (const std::string_view key : keys) {
    const MetricColumn& c = metric_column(key);
    out.push_back(markdown_cell(m.*c.member, c.definition->decimals));
  }
  return out;
}

std::vector<std::string> csv_headers(const std::vector<std::string_view>& keys) {
  std::vector<std::string> out;
  for (const std::string_view key : keys) {
    out.emplace_back(metric_column(key).key);
    out.push_back(fmt::format("{}_status", key));
  }
  return out;
}

std::vector<std::string> csv_cells(const FlightMetrics& m, const std::vector<std::string_view>& keys) {
  std::vector<std::string> out;
  for (const std::string_view key : keys) {
    const Metric& metric = m.*metric_column(key).member;
    out.push_back(csv_value(metric));
    out.emplace_back(to_string(metric.status()));
  }
  return out;
}

nlohmann::ordered_json metrics_json(const FlightMetrics& m) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const MetricColumn& c : kMetricColumns) j[std::string(c.key)] = metric_json(m.*c.member);
  return j;
}

std::vector<std::string_view> all_metric_keys() {
  std::vector<std::string_view> keys;
  for (const MetricColumn& c : kMetricColumns) keys.push_back(c.key);
  return keys;
}

std::vector<std::string_view> metric_keys_for(faults::MeasuredQuantity quantity) {
  std::vector<std::string_view> keys;
  for (const MetricColumn& c : kMetricColumns)
    if (c.definition->applies_to(quantity)) keys.push_back(c.key);
  return keys;
}

std::vector<std::string_view> summary_metric_keys() {
  std::vector<std::string_view> keys;
  for (const MetricColumn& c : kMetricColumns)
    if (c.definition->in_summary) keys.push_back(c.key);
  return keys;
}

}  // namespace quadfault::reports
