#include "quadfault/faults/rotor_telemetry_dropout.hpp"

#include <algorithm>
#include <limits>

namespace quadfault::faults {

RotorTelemetryDropout::RotorTelemetryDropout(const RotorTelemetryDropoutParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void RotorTelemetryDropout::perturb_onboard(double t_s, std::mt19937_64& /*rng*/,
                                            core::AttitudeMeasurement& meas) noexcept {
  // Outside the window every report is kept as the latest; a window from t = 0 holds the first one.
  if (!params_.schedule.active(t_s) || !holding_) {
    held_rpm_ = meas.rotor_speed_rpm;
    held_t_s_ = t_s;
    holding_ = true;
    if (!params_.schedule.active(t_s)) return;
  }
  meas.rotor_speed_rpm = held_rpm_;
  meas.rotor_speed_age_s = std::max(meas.rotor_speed_age_s, t_s - held_t_s_);
}

}  // namespace quadfault::faults
