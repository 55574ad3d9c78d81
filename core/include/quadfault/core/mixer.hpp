#pragma once
// The mixer (eq 25 with the gains of eq 37): scaled inputs (U1..U4) to rotor speed commands.
//
// Rotor layout of eq 1 (body frame, Z up): rotor 1 at (+L, 0), rotor 2 at (0, -L), rotor 3 at
// (-L, 0), rotor 4 at (0, +L), so that U2 = (F4 - F2) L is the roll torque about X_B,
// U3 = (F3 - F1) L the pitch torque about Y_B and U4 = M1 - M2 + M3 - M4 the yaw torque.
// Eq 1 fixes the signs (model.md: "eq 1 wins"):
//   Omega1 = kT U1 - k_theta U3 + k_psi U4,   Omega2 = kT U1 - k_phi U2 - k_psi U4,
//   Omega3 = kT U1 + k_theta U3 + k_psi U4,   Omega4 = kT U1 + k_phi U2 - k_psi U4.
// U1 is scaled so that kT U1 is the speed at which each rotor gives a quarter of the thrust
// (inverse of eq 34). Speeds are clamped to the rotor's [1, 8000] RPM.
#include "quadfault/core/fields.hpp"
#include "quadfault/core/detail/fixed_power.hpp"
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/types.hpp"

namespace quadfault::core {

struct MixerParams {
  double thrust_gain_rpm = 4000.0;   ///< kT of eq 37 (RPM per scaled U1)
  double roll_gain_rpm = 40.0;       ///< k_phi of eq 37 (RPM per scaled U2)
  double pitch_gain_rpm = 40.0;      ///< k_theta of eq 37 (RPM per scaled U3)
  double yaw_gain_rpm = 40.0;        ///< k_psi of eq 37 (RPM per scaled U4)
  RotorCurve rotor;                  ///< eq 34 for the U1 scaling and the speed limits (not a gain)
  void validate() const;
  /// The four gains of eq 37 (the rotor curve is the vehicle's, not tuned).
  template <class V>
  void visit(V& v) {
    v.number("thrust_gain_rpm", thrust_gain_rpm, Need::optional, {"RPM", Range::positive(), "kT of eq 37: rotor speed per scaled thrust input U1"});
    v.number("roll_gain_rpm", roll_gain_rpm, Need::optional, {"RPM", Range::positive(), "k_phi of eq 37: rotor speed per scaled roll input U2"});
    v.number("pitch_gain_rpm", pitch_gain_rpm, Need::optional, {"RPM", Range::positive(), "k_theta of eq 37: rotor speed per scaled pitch input U3"});
    v.number("yaw_gain_rpm", yaw_gain_rpm, Need::optional, {"RPM", Range::positive(), "k_psi of eq 37: rotor speed per scaled yaw input U4"});
  }
};

/// Scaled inputs of eq 25: U1 in units of kT RPM, U2..U4 in units of k RPM.
struct ScaledInputs {
  double thrust = 0.0;
  Vec3 torque = Vec3::Zero();  ///< (U2, U3, U4)
};

class Mixer {
 public:
  explicit Mixer(const MixerParams& params);
  /// Scaled U1 for a total thrust (N): kT U1 = Omega with 4 F(Omega) = thrust_N (eq 34), i.e.
  /// Omega = (thrust_N / 4)^(1/eF) kF^(-1/eF), the power by FixedPower (relative error < 1e-15).
  [[nodiscard]] double scaled_thrust(double thrust_N) const noexcept {
    const double per_rotor_N = thrust_N > 0.0 ? 0.25 * thrust_N : 0.0;
    return inverse_thrust_power_(per_rotor_N) * scaled_speed_per_power_;
  }
  /// Eq 25 with the signs of eq 1, clamped to the speed limits.
  [[nodiscard]] Vec4 mix_rpm(const ScaledInputs& u) const noexcept {
    const double base = params_.thrust_gain_rpm * u.thrust;
    const double roll = params_.roll_gain_rpm * u.torque.x();
    const double pitch = params_.pitch_gain_rpm * u.torque.y();
    const double yaw = params_.yaw_gain_rpm * u.torque.z();
    // Eq 25 with the signs of eq 1 (see the header).
    const Vec4 speed(base - pitch + yaw, base - roll - yaw, base + pitch + yaw, base + roll - yaw);
    return speed.cwiseMax(params_.rotor.min_speed_rpm).cwiseMin(params_.rotor.max_speed_rpm);
  }
  /// The exact inverse of the unclamped eq 25.
  [[nodiscard]] ScaledInputs unmix(const Vec4& speed_rpm) const noexcept;
  [[nodiscard]] const MixerParams& params() const noexcept { return params_; }

 private:
  MixerParams params_;
  FixedPower inverse_thrust_power_;   ///< x^(1/eF), the inverse of eq 34 without its coefficient
  double scaled_speed_per_power_;     ///< kF^(-1/eF) / kT
};

}  // namespace quadfault::core
