#pragma once
// The four rotors of eq 1: where they sit, which way their drag torque acts, and their loads
// from the identified static curves (eq 34-35).
#include <array>

#include "quadfault/core/detail/fixed_power.hpp"
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/types.hpp"

namespace quadfault::plant {

inline constexpr int kRotorCount = 4;

/// Sign of rotor i's drag torque on the body about Z_B, so that U4 = M1 - M2 + M3 - M4 (eq 1).
inline constexpr std::array<double, kRotorCount> kYawTorqueSign{1.0, -1.0, 1.0, -1.0};

/// Sign of rotor i's spin about Z_B: opposite to the reaction torque it puts on the body.
/// (The paper's "clockwise" / "counter-clockwise" of section 2.1 depend on the viewpoint; eq 1's
/// signs fix the physics.) Only the rotor imbalance force, which turns with the rotor, needs it.
inline constexpr std::array<double, kRotorCount> kSpinSign{-1.0, 1.0, -1.0, 1.0};

/// Rotor i's hub in the body frame (eq 1 layout): 1 at (+L, 0), 2 at (0, -L), 3 at (-L, 0), 4 at (0, +L).
[[nodiscard]] inline core::Vec3 rotor_position_B_m(int i, double arm_m) noexcept {
  switch (i) {
    case 0: return {arm_m, 0.0, 0.0};
    case 1: return {0.0, -arm_m, 0.0};
    case 2: return {-arm_m, 0.0, 0.0};
    default: return {0.0, arm_m, 0.0};
  }
}

/// Thrust (N, along +Z_B) and drag torque magnitude (N m) of the four rotors.
struct RotorLoads {
  core::Vec4 thrust_N = core::Vec4::Zero();
  core::Vec4 torque_Nm = core::Vec4::Zero();
};

/// Eq 34-35 for the four rotors, with the powers precomputed for the curve's exponents
/// (core::FixedPowerPair, relative error < 1e-15 against std::pow, about 3x faster).
class RotorModel {
 public:
  explicit RotorModel(const core::RotorCurve& curve)
      : curve_(curve), powers_(curve.thrust_exponent, curve.torque_exponent) {}

  /// F_i = e_i kF Omega_i^eF, M_i = e_i kM Omega_i^eM, e_i the rotor's efficiency.
  [[nodiscard]] RotorLoads loads(const core::Vec4& speed_rpm,
                                 const std::array<double, kRotorCount>& efficiency) const noexcept {
    RotorLoads out;
    for (int i = 0; i < kRotorCount; ++i) {
      const double e = efficiency[static_cast<std::size_t>(i)];
      const Eigen::Array2d thrust_torque_power = powers_(speed_rpm[i]);  // (Omega^eF, Omega^eM)
      out.thrust_N[i] = e * curve_.thrust_coeff * thrust_torque_power[0];
      out.torque_Nm[i] = e * curve_.torque_coeff * thrust_torque_power[1];
    }
    return out;
  }
  [[nodiscard]] const core::RotorCurve& curve() const noexcept { return curve_; }

 private:
  core::RotorCurve curve_;
  core::FixedPowerPair powers_;  ///< (Omega^eF, Omega^eM) from one split of Omega
};

inline constexpr double kRpmToRadps = 0.10471975511965977;  ///< 2 pi / 60

/// An angle brought back into [-pi, pi] after a step of less than a turn (cheaper than std::remainder).
[[nodiscard]] inline double wrap_phase_rad(double a) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  if (a > kPi) return a - 2.0 * kPi;
  if (a < -kPi) return a + 2.0 * kPi;
  return a;
}

}  // namespace quadfault::plant
