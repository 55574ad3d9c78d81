// Overshoot (% of |S|): max(0, max over pre-fault post-step samples of e_k / S) times 100; 0 when
// the response never passes the target. Sample maxima, no interpolation. not_applicable when the
// pre-fault window holds no sample.
#include <algorithm>

#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric overshoot(const detail::MetricInput& in) {
  const auto [from, to] = detail::pre_fault_samples(in);
  if (from >= to) return Metric();
  const auto& p = in.series.progress;
  const double peak_progress =
      *std::max_element(p.begin() + static_cast<std::ptrdiff_t>(from), p.begin() + static_cast<std::ptrdiff_t>(to));
  // e_k / S = p_k - 1.
  return Metric::of(std::max(0.0, peak_progress - 1.0) * 100.0);
}

}  // namespace

constinit const MetricDefinition metric_definitions::overshoot_pct{
    "Overshoot (%)", 1, "% of \\|step\\|", "largest excursion past the target before the fault", true, std::nullopt,
    MetricDefinition::Source::trace, &overshoot};

}  // namespace quadfault::reports
