#pragma once
// What the paper says about one controller in one scenario, and whether our run reproduces it.
#include <optional>
#include <string>
#include <string_view>

#include "quadfault/faults/metric_spec.hpp"
#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports {

/// One claim of the paper (model.md section 6), e.g. Fig 7a, BS: "SSE 10 %", outside the band.
struct PaperClaim {
  std::string controller;                ///< the ControllerRun::controller it is about ("dob", "bs", ...)
  std::string paper_figure;              ///< the paper's words, printed beside ours: "SSE 10 %"
  std::optional<double> paper_sse_pct;   ///< the SSE the paper prints (% of the step), when it prints one
  bool inside_band = true;               ///< the paper says the response ends inside the band (true) or not
  std::optional<double> within_s;        ///< the paper says it is inside the band for good within this
                                         ///< time after the disturbance onset (spec.fault_onset_s), or after
                                         ///< the step when there is none ("within about 3 s" -> 3); only
                                         ///< with inside_band
  std::string less_vibration_than;       ///< the paper says it vibrates less than this controller in the
                                         ///< same scenario ("less vibration", Fig 14); empty: no such claim
};

enum class Verdict {
  reproduced,      ///< our run agrees with the claim
  not_reproduced,  ///< our run contradicts the claim (including an aborted flight)
  not_run,         ///< no run of the claim's controller in this scenario
};

/// Stable name: "reproduced", "not_reproduced", "not_run".
[[nodiscard]] std::string_view to_string(Verdict verdict) noexcept;

struct ClaimVerdict {
  Verdict verdict = Verdict::not_run;
  std::string reason;  ///< one sentence with our numbers, e.g. "SSE 0.41 % <= 2.00 % band"
};

/// The claim's test. "Inside the band" means our sse_abs_pct <= spec.band_pct; with within_s it
/// also needs recovery_time_s <= within_s (settling_time_s when the spec has no fault onset). A
/// claim that the response stays outside the band is reproduced when sse_abs_pct > spec.band_pct.
/// With less_vibration_than it also needs our vibration (vibration_m, or vibration_mps for a
/// velocity study) below `rival`'s, the named controller's metrics in the same scenario (null: not
/// run there, so the claim is not_run). An aborted flight (no SSE) reproduces no claim: the paper
/// reports bounded responses for every controller.
[[nodiscard]] ClaimVerdict judge_claim(const PaperClaim& claim, const FlightMetrics& ours, const faults::MetricSpec& spec,
                                       const FlightMetrics* rival = nullptr);

}  // namespace quadfault::reports
