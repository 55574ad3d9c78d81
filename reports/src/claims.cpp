#include "quadfault/reports/claims.hpp"

#include <fmt/format.h>

#include "quadfault/reports/number_format.hpp"

namespace quadfault::reports {

std::string_view to_string(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::not_reproduced: return "not_reproduced";
    case Verdict::not_run: return "not_run";
  }
  return "unknown";
}

ClaimVerdict judge_claim(const PaperClaim& claim, const FlightMetrics& ours, const MetricSpec& spec) {
  const std::string band = format_fixed(spec.band_pct, 2);
  if (!ours.sse_abs_pct.ok()) {
    return {Verdict::not_reproduced,
            fmt::format("no steady-state error: {} ({})", to_string(ours.sse_abs_pct.status()), plant::to_string(ours.outcome))};
  }
  const double sse_pct = *ours.sse_abs_pct.value();
  const std::string sse = format_fixed(sse_pct, 2);
  const bool inside = sse_pct <= spec.band_pct;
  if (!claim.inside_band) {
    if (inside) return {Verdict::not_reproduced, fmt::format("SSE {} % <= {} % band, the paper says outside", sse, band)};
    return {Verdict::reproduced, fmt::format("SSE {} % > {} % band", sse, band)};
  }
  if (!inside) return {Verdict::not_reproduced, fmt::format("SSE {} % > {} % band", sse, band)};
  if (!claim.within_s) return {Verdict::reproduced, fmt::format("SSE {} % <= {} % band", sse, band)};
  const std::string bound = format_fixed(*claim.within_s, 2);
  if (!ours.recovery_time_s.ok()) {
    return {Verdict::not_reproduced, fmt::format("SSE {} % <= {} % band, but recovery time {} (paper: within {} s)",
                                                 sse, band, to_string(ours.recovery_time_s.status()), bound)};
  }
  const double recovery_s = *ours.recovery_time_s.value();
  const std::string recovery = format_fixed(recovery_s, 2);
  if (recovery_s > *claim.within_s) {
    return {Verdict::not_reproduced,
            fmt::format("SSE {} % <= {} % band, but recovery {} s > {} s", sse, band, recovery, bound)};
  }
  return {Verdict::reproduced, fmt::format("SSE {} % <= {} % band, recovery {} s <= {} s", sse, band, recovery, bound)};
}

}  // namespace quadfault::reports
