#include "quadfault/reports/claims.hpp"

#include <fmt/format.h>

#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::reports {

std::string_view to_string(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::not_reproduced: return "not_reproduced";
    case Verdict::not_run: return "not_run";
  }
  return "unknown";
}

namespace {

/// The band part of the claim (and its time), as judge_claim documents it.
ClaimVerdict judge_band(const PaperClaim& claim, const FlightMetrics& ours, const faults::MetricSpec& spec) {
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
  // The time to the band for good: from the disturbance when there is one, else from the step.
  const bool from_fault = spec.fault_onset_s.has_value();
  const Metric& timed = from_fault ? ours.recovery_time_s : ours.settling_time_s;
  const std::string_view what = from_fault ? "recovery" : "settling";
  if (!timed.ok()) {
    return {Verdict::not_reproduced, fmt::format("SSE {} % <= {} % band, but {} time {} (paper: within {} s)", sse,
                                                 band, what, to_string(timed.status()), bound)};
  }
  const std::string time = format_fixed(*timed.value(), 2);
  if (*timed.value() > *claim.within_s)
    return {Verdict::not_reproduced, fmt::format("SSE {} % <= {} % band, but {} {} s > {} s", sse, band, what, time, bound)};
  return {Verdict::reproduced, fmt::format("SSE {} % <= {} % band, {} {} s <= {} s", sse, band, what, time, bound)};
}

const Metric& vibration_of(const FlightMetrics& m, const faults::MetricSpec& spec) {
  return spec.quantity() == faults::MeasuredQuantity::velocity ? m.vibration_mps : m.vibration_m;
}

}  // namespace

ClaimVerdict judge_claim(const PaperClaim& claim, const FlightMetrics& ours, const faults::MetricSpec& spec,
                         const FlightMetrics* rival) {
  ClaimVerdict verdict = judge_band(claim, ours, spec);
  if (claim.less_vibration_than.empty() || verdict.verdict != Verdict::reproduced) return verdict;
  if (!rival) return {Verdict::not_run, fmt::format("{} not run in this scenario", claim.less_vibration_than)};
  const Metric& mine = vibration_of(ours, spec);
  const Metric& theirs = vibration_of(*rival, spec);
  if (!mine.ok() || !theirs.ok())
    return {Verdict::not_reproduced, fmt::format("{}; no vibration to compare ({} against {})", verdict.reason,
                                                 to_string(mine.status()), to_string(theirs.status()))};
  const std::string unit(spec.unit());
  const std::string comparison = fmt::format("vibration {} {} {} {}'s {} {}", format_fixed(*mine.value(), 4), unit,
                                             *mine.value() < *theirs.value() ? "<" : ">=", claim.less_vibration_than,
                                             format_fixed(*theirs.value(), 4), unit);
  const bool less = *mine.value() < *theirs.value();
  return {less ? Verdict::reproduced : Verdict::not_reproduced,
          fmt::format("{}{} {}", verdict.reason, less ? "," : ", but", comparison)};
}

}  // namespace quadfault::reports
