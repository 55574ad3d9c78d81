#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {

core::Vec4 clamp_speed_rpm(const core::RotorCurve& curve, const core::Vec4& speed_rpm) noexcept {
  return speed_rpm.cwiseMax(curve.min_speed_rpm).cwiseMin(curve.max_speed_rpm);
}

double hover_speed_rpm(const core::RotorCurve& curve, double mass_kg, double gravity_mps2) noexcept {
  return curve.speed_for_thrust_rpm(mass_kg * gravity_mps2 / kRotorCount);
}

}  // namespace quadfault::plant
