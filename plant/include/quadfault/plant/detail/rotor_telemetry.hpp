#pragma once
// The vehicle's rotor-speed telemetry (what the ESCs report to the on-board controller): the
// actual rotor speeds behind a first-order lag of its own, tau_t (the ESC's speed estimate over
// its commutation periods and the report's latency), updated once per physics step dt with the
// speed at the end of the step held over the next:
//   y+ = y + (1 - e^(-dt/tau_t)) (Omega - y),
// the exact response of tau_t y' = Omega - y to a held input, so a step reaches 1 - e^-1 = 63.2 %
// after tau_t. tau_t = 0 reports the actual speeds.
// Internal (detail/): the flight's data (plant/src/flight_data.hpp).
#include "quadfault/core/types.hpp"

namespace quadfault::plant {

class RotorTelemetry {
 public:
  /// time_constant_s >= 0, dt_s > 0 (the flight model validates both); starts at initial_rpm.
  RotorTelemetry(double time_constant_s, double dt_s, const core::Vec4& initial_rpm) noexcept;
  /// One physics step with the actual speeds actual_rpm at its end.
  void update(const core::Vec4& actual_rpm) noexcept { speed_rpm_ += gain_ * (actual_rpm - speed_rpm_); }
  [[nodiscard]] const core::Vec4& speed_rpm() const noexcept { return speed_rpm_; }

 private:
  double gain_;  ///< 1 - e^(-dt/tau_t), 1 for tau_t = 0
  core::Vec4 speed_rpm_;
};

}  // namespace quadfault::plant
