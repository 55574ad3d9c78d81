#include "quadfault/core/mixer.hpp"

#include <cmath>

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void MixerParams::validate() const {
  require_fields("MixerParams", *this);
  rotor.validate();
}

Mixer::Mixer(const MixerParams& params)
    : params_((params.validate(), params)),
      inverse_thrust_power_(1.0 / params.rotor.thrust_exponent),
      scaled_speed_per_power_(std::pow(params.rotor.thrust_coeff, -1.0 / params.rotor.thrust_exponent) /
                              params.thrust_gain_rpm) {}

ScaledInputs Mixer::unmix(const Vec4& s) const noexcept {
  ScaledInputs u;
  u.thrust = 0.25 * s.sum() / params_.thrust_gain_rpm;
  u.torque = Vec3((s[3] - s[1]) / (2.0 * params_.roll_gain_rpm),
                  (s[2] - s[0]) / (2.0 * params_.pitch_gain_rpm),
                  (s[0] - s[1] + s[2] - s[3]) / (4.0 * params_.yaw_gain_rpm));
  return u;
}

}  // namespace quadfault::core
