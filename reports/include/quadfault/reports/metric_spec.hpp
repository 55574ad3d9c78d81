#pragma once
// What to measure in a flight: the axis, the quantity (position or velocity), the reference step
// and the fault onset. Reports know nothing of scenario files; matrix::report_metric_spec
// (reports/matrix/cell_runner.hpp) makes one from a faults::Scenario.
#include <algorithm>
#include <optional>
#include <string_view>

#include "quadfault/plant/trace.hpp"

namespace quadfault::reports {

/// The signal the metrics judge on MetricSpec::axis.
enum class MeasuredQuantity {
  position,  ///< y_k = pos_m[axis] against the recorded reference ref_pos_m[axis] (Fig 7, 10-14)
  velocity,  ///< y_k = vel_mps[axis] against the velocity step itself (the speed-control study, Fig 8)
};

/// The step the metrics of metrics.hpp are measured against. The step size is
/// step() = target - initial (non-zero); the settling band is
/// target +- band_pct / 100 * |step()| (the paper's "2 % bounds", Fig 7).
///
/// Units: initial, target, step() and band() are in unit(): m for position, m/s for velocity
/// (one spec type serves both studies, so their names carry no unit).
struct MetricSpec {
  int axis = 2;                                ///< world axis measured: 0 = x, 1 = y, 2 = z (Z up)
  double step_time_s = 0.0;                    ///< time the reference starts to move from initial to target
  double initial = 0.0;                        ///< position (velocity: m/s) on `axis` before the step
  double target = 1.0;                         ///< position (velocity: m/s) on `axis` the reference settles at
  std::optional<double> fault_onset_s;         ///< first time a fault acts; none for a fault-free flight
  double band_pct = 2.0;                       ///< half-width of the settling band in % of |step()|, (0, 100)
  double final_window_s = 2.0;                 ///< length of the final window of the steady-state error
  /// End of that window (s); none: the end of the flight. A scenario that judges the steady state
  /// before a later event (a payload removed at 14 s) ends the window there.
  std::optional<double> window_end_s;
  MeasuredQuantity quantity = MeasuredQuantity::position;  ///< the signal judged on `axis`

  [[nodiscard]] double step() const noexcept { return target - initial; }
  /// The steady-state window [start, end] of a flight whose last sample is at t_end_s:
  /// end = min(window_end_s, t_end_s) (t_end_s without window_end_s), start = max(end - final_window_s, step_time_s).
  [[nodiscard]] double window_end(double t_end_s) const noexcept {
    return window_end_s ? std::min(*window_end_s, t_end_s) : t_end_s;
  }
  [[nodiscard]] double window_start(double t_end_s) const noexcept {
    return std::max(window_end(t_end_s) - final_window_s, step_time_s);
  }
  /// Half-width of the settling band (m; m/s for velocity).
  [[nodiscard]] double band() const noexcept;
  /// "m" for position, "m/s" for velocity: the unit of initial, target, step() and band().
  [[nodiscard]] std::string_view unit() const noexcept;
  /// The judged signal y_k of `sample` on `axis`: pos_m[axis] or vel_mps[axis].
  [[nodiscard]] double measured(const plant::TraceSample& sample) const noexcept;
  /// The reference r_k of `sample` on `axis`. Position: the recorded ref_pos_m[axis]. Velocity: the
  /// trace records no reference velocity, so r_k is the step itself, initial for
  /// t_k < step_time_s and target from step_time_s on.
  [[nodiscard]] double reference(const plant::TraceSample& sample) const noexcept;
  /// Throws core::InvalidParameter (a std::invalid_argument) naming the field, its value and the rule.
  void validate() const;
};

/// "x", "y" or "z" for axis 0, 1, 2.
[[nodiscard]] std::string_view axis_name(int axis) noexcept;

/// "position" or "velocity", as written in report.json.
[[nodiscard]] std::string_view to_string(MeasuredQuantity quantity) noexcept;

}  // namespace quadfault::reports
