#pragma once
// What the paper says about one controller in one scenario, and whether our run reproduces it.
#include <optional>
#include <string>
#include <string_view>

#include "quadfault/reports/metric_spec.hpp"
#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports {

/// One claim of the paper (model.md section 6), e.g. Fig 7a, BS: "SSE 10 %", outside the band.
struct PaperClaim {
  std::string controller;                ///< the ControllerRun::controller it is about ("dob", "bs", ...)
  std::string paper_figure;              ///< the paper's words, printed beside ours: "SSE 10 %"
  std::optional<double> paper_sse_pct;   ///< the SSE the paper prints (% of the step), when it prints one
  bool inside_band = true;               ///< the paper says the response ends inside the band (true) or not
  std::optional<double> within_s;        ///< the paper says it is back inside the band within this time
                                         ///< after the fault ("within about 3 s" -> 3); only with inside_band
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
/// also needs recovery_time_s <= within_s. A claim that the response stays outside the band is
/// reproduced when sse_abs_pct > spec.band_pct. An aborted flight (no SSE) reproduces no claim:
/// the paper reports bounded responses for every controller.
[[nodiscard]] ClaimVerdict judge_claim(const PaperClaim& claim, const FlightMetrics& ours, const MetricSpec& spec);

}  // namespace quadfault::reports
