#pragma once
// The identified static rotor curves (eq 34-35): F = kF * Omega^eF, M = kM * Omega^eM, Omega in RPM.
#include <cmath>

#include "quadfault/core/types.hpp"

namespace quadfault::core {

struct RotorCurve {
  double thrust_coeff = 2.56e-5;    ///< kF of eq 34 (N per RPM^eF)
  double thrust_exponent = 1.37;    ///< eF of eq 34
  double torque_coeff = 1.20e-6;    ///< kM of eq 35 (N m per RPM^eM)
  double torque_exponent = 1.25;    ///< eM of eq 35
  double min_speed_rpm = 1.0;       ///< lower speed limit (section 5.1)
  double max_speed_rpm = 8000.0;    ///< upper speed limit (section 5.1)

  /// Eq 34: thrust of one rotor at speed_rpm (N).
  [[nodiscard]] double thrust_N(double speed_rpm) const noexcept {
    return thrust_coeff * std::pow(speed_rpm, thrust_exponent);
  }
  /// Eq 35: drag torque of one rotor at speed_rpm (N m).
  [[nodiscard]] double torque_Nm(double speed_rpm) const noexcept {
    return torque_coeff * std::pow(speed_rpm, torque_exponent);
  }
  /// Inverse of eq 34: the speed (RPM) at which one rotor gives thrust_N (thrust_N >= 0).
  [[nodiscard]] double speed_for_thrust_rpm(double thrust_N) const noexcept {
    return std::pow(thrust_N / thrust_coeff, 1.0 / thrust_exponent);
  }
  /// Hover trim: the speed at which four rotors carry mass_kg, (m g / 4 / kF)^(1/eF) (eq 34).
  [[nodiscard]] double hover_speed_rpm(double mass_kg, double gravity_mps2) const noexcept {
    return speed_for_thrust_rpm(0.25 * mass_kg * gravity_mps2);
  }
  /// The slope of eq 34 at speed_rpm: dF/dOmega = eF kF Omega^(eF-1) (N per RPM).
  [[nodiscard]] double thrust_slope_N_per_rpm(double speed_rpm) const noexcept {
    return thrust_exponent * thrust_coeff * std::pow(speed_rpm, thrust_exponent - 1.0);
  }
  /// The slope of eq 35 at speed_rpm: dM/dOmega = eM kM Omega^(eM-1) (N m per RPM).
  [[nodiscard]] double torque_slope_Nm_per_rpm(double speed_rpm) const noexcept {
    return torque_exponent * torque_coeff * std::pow(speed_rpm, torque_exponent - 1.0);
  }
  /// Four speeds clamped to the limits [min_speed_rpm, max_speed_rpm] (section 5.1).
  [[nodiscard]] Vec4 clamp_rpm(const Vec4& speed_rpm) const noexcept {
    return speed_rpm.cwiseMax(min_speed_rpm).cwiseMin(max_speed_rpm);
  }

  void validate() const;
};

}  // namespace quadfault::core
