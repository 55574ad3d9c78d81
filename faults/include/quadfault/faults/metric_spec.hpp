#pragma once
// How a step study is judged: one type from the scenario file to the metrics (issue 14). Its file
// fields are the scenario's `metric:` block (visit(), read once by the parser); resolve_metric
// (scenario.hpp) places the step on the cell's reference and finds the disturbance onset, and
// reports::compute_metrics judges a trace with the result.
#include <algorithm>
#include <optional>
#include <string_view>

#include "quadfault/faults/fields.hpp"
#include "quadfault/plant/trace.hpp"

namespace quadfault::faults {

/// The signal the metrics judge on MetricSpec::axis.
enum class MeasuredQuantity {
  position,  ///< y_k = pos_W_m[axis] against the recorded reference ref_pos_W_m[axis] (Fig 7, 10-14)
  velocity,  ///< y_k = vel_W_mps[axis] against the velocity step itself (the speed-control study, Fig 8)
};

/// The step the metrics of reports/metrics.hpp are measured against, and their windows. The step is
/// step() = target - initial (non-zero); the settling band is target +- band_pct / 100 * |step()|
/// (the paper's "2 % bounds", Fig 7). initial, target, step() and band() are in unit(): m for
/// position, m/s for velocity (one type serves both studies, so their names carry no unit).
struct MetricSpec {
  static constexpr std::string_view kAxisNames[] = {"x", "y", "z"};

  // From the file.
  int axis = 2;                         ///< world axis judged: 0 = x, 1 = y, 2 = z (Z up)
  std::optional<double> step_m;         ///< size of the position step the errors are a percentage of
  std::optional<double> step_mps;       ///< size of the velocity step (speed-control studies)
  /// The steady-state window [window_from_s, window_to_s]. A flight that ends before window_to_s
  /// (it diverged) is judged over the window of the same length ending at its last sample.
  double window_from_s = 0.0;
  double window_to_s = 0.0;
  double band_pct = 2.0;                ///< half-width of the settling band in % of |step()|
  std::optional<double> settle_from_s;  ///< recovery is measured from here (the disturbance onset)

  // Resolved from the cell's reference and faults by resolve_metric, not read from the file.
  double step_time_s = 0.0;             ///< time the reference starts to move from initial to target
  double initial = 0.0;                 ///< value on `axis` before the step: target - (+-size)
  double target = 0.0;                  ///< value on `axis` the reference settles at
  std::optional<double> fault_onset_s;  ///< the disturbance recovery_time_s counts from; none: no fault

  [[nodiscard]] MeasuredQuantity quantity() const noexcept {
    return step_mps ? MeasuredQuantity::velocity : MeasuredQuantity::position;
  }
  /// The file's step size (m or m/s, whichever is given; positive).
  [[nodiscard]] double step_size() const noexcept { return step_m ? *step_m : step_mps.value_or(0.0); }
  [[nodiscard]] double step() const noexcept { return target - initial; }
  /// Half-width of the settling band in unit().
  [[nodiscard]] double band() const noexcept;
  /// "m" for position, "m/s" for velocity: the unit of initial, target, step() and band().
  [[nodiscard]] std::string_view unit() const noexcept;
  [[nodiscard]] double window_length_s() const noexcept { return window_to_s - window_from_s; }
  /// The steady-state window of a flight whose last sample is at t_end_s:
  /// end = min(window_to_s, t_end_s), start = max(end - window_length_s(), step_time_s).
  [[nodiscard]] double window_end(double t_end_s) const noexcept { return std::min(window_to_s, t_end_s); }
  [[nodiscard]] double window_start(double t_end_s) const noexcept {
    return std::max(window_end(t_end_s) - window_length_s(), step_time_s);
  }
  /// The judged signal y_k of `sample` on `axis`: pos_W_m[axis] or vel_W_mps[axis].
  [[nodiscard]] double measured(const plant::TraceSample& sample) const noexcept;
  /// The reference r_k of `sample` on `axis`. Position: the recorded ref_pos_W_m[axis]. Velocity: the
  /// trace records no reference velocity, so r_k is the step itself, initial for
  /// t_k < step_time_s and target from step_time_s on.
  [[nodiscard]] double reference(const plant::TraceSample& sample) const noexcept;

  template <class V>
  void visit(V& v) {
    v.choice("axis", axis, kAxisNames, Need::required);
    v.optional_number("step_m", step_m);
    v.optional_number("step_mps", step_mps);
    v.number("window_from_s", window_from_s, Need::required);
    v.number("window_to_s", window_to_s, Need::required);
    v.number("band_pct", band_pct, Need::optional);
    v.optional_number("settle_from_s", settle_from_s);
  }
  /// The file's rules for a flight of duration_s (keys relative to the section).
  void validate(double duration_s) const;
  /// The rules of a resolved spec (a finite, non-zero step; finite onset): what the metrics need.
  /// Both throw core::InvalidParameter naming the field, its value and the rule.
  void validate_resolved() const;
};

/// "x", "y" or "z" for axis 0, 1, 2.
[[nodiscard]] std::string_view axis_name(int axis) noexcept;

/// "position" or "velocity", as written in report.json.
[[nodiscard]] std::string_view to_string(MeasuredQuantity quantity) noexcept;

}  // namespace quadfault::faults
