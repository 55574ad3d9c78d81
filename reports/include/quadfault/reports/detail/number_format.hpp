#pragma once
// Fixed number formatting for every table (fmt, locale-independent): the same double always gives
// the same bytes.
// Internal (detail/): the report's and the matrix's tables.
#include <string>
#include <string_view>

#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports {

/// `value` with exactly `decimals` digits after the point ("1.50"); a result that rounds to zero
/// never carries a minus sign ("-0.00" is written "0.00"). Non-finite values give "nan", "inf",
/// "-inf".
[[nodiscard]] std::string format_fixed(double value, int decimals);

/// A metric in a line of text: its value by format_fixed and its unit ("0.0123 m"; unit "" for
/// none, " %" spaced as wanted), or its status word alone when it holds no value ("never_settled").
[[nodiscard]] std::string metric_text(const Metric& metric, int decimals, std::string_view unit);

/// Decimals of the machine formats (CSV and JSON): 6, enough for microseconds and micrometres.
inline constexpr int kMachineDecimals = 6;

/// `value` rounded to kMachineDecimals decimals, as the nearest double to that decimal: JSON then
/// prints the short decimal ("0.123457"), and CSV and JSON hold the same number.
[[nodiscard]] double round_for_machines(double value);

}  // namespace quadfault::reports
