#include "quadfault/reports/detail/number_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace quadfault::reports {

std::string format_fixed(double value, int decimals) {
  std::string text = fmt::format("{:.{}f}", value, decimals);
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string metric_text(const Metric& metric, int decimals, std::string_view unit) {
  if (!metric.ok()) return std::string(to_string(metric.status()));
  return format_fixed(*metric.value(), decimals) + std::string(unit);
}

double round_for_machines(double value) {
  if (!std::isfinite(value)) return value;
  const std::string text = format_fixed(value, kMachineDecimals);
  return std::strtod(text.c_str(), nullptr);
}

}  // namespace quadfault::reports
