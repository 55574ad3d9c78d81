#include "quadfault/core/mixer.hpp"

#include "quadfault/core/validation.hpp"

namespace quadfault::core {

void MixerParams::validate() const {
  constexpr std::string_view kOwner = "MixerParams";
  require_positive(kOwner, "thrust_gain_rpm", thrust_gain_rpm);
  require_positive(kOwner, "roll_gain_rpm", roll_gain_rpm);
  require_positive(kOwner, "pitch_gain_rpm", pitch_gain_rpm);
  require_positive(kOwner, "yaw_gain_rpm", yaw_gain_rpm);
  rotor.validate();
}

Mixer::Mixer(const MixerParams& params) : params_((params.validate(), params)) {}

double Mixer::scaled_thrust(double thrust_N) const noexcept {
  const double per_rotor_N = thrust_N > 0.0 ? 0.25 * thrust_N : 0.0;
  return params_.rotor.speed_for_thrust_rpm(per_rotor_N) / params_.thrust_gain_rpm;
}

Vec4 Mixer::mix_rpm(const ScaledInputs& u) const noexcept {
  const double base = params_.thrust_gain_rpm * u.thrust;
  const double roll = params_.roll_gain_rpm * u.torque.x();
  const double pitch = params_.pitch_gain_rpm * u.torque.y();
  const double yaw = params_.yaw_gain_rpm * u.torque.z();
  // Eq 25 with the signs of eq 1 (see the header).
  const Vec4 speed(base - pitch + yaw, base - roll - yaw, base + pitch + yaw, base + roll - yaw);
  return speed.cwiseMax(params_.rotor.min_speed_rpm).cwiseMin(params_.rotor.max_speed_rpm);
}

ScaledInputs Mixer::unmix(const Vec4& s) const noexcept {
  ScaledInputs u;
  u.thrust = 0.25 * s.sum() / params_.thrust_gain_rpm;
  u.torque = Vec3((s[3] - s[1]) / (2.0 * params_.roll_gain_rpm),
                  (s[2] - s[0]) / (2.0 * params_.pitch_gain_rpm),
                  (s[0] - s[1] + s[2] - s[3]) / (4.0 * params_.yaw_gain_rpm));
  return u;
}

}  // namespace quadfault::core
