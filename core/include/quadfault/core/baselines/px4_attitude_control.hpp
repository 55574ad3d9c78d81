#pragma once
// PX4's on-board attitude and rate controllers (PX4-Autopilot v1.14), for world Z up / body Z
// along the thrust (quaternion algebra is frame-agnostic; only the thrust axis e_z differs):
//  AttitudeControl::update (src/modules/mc_att_control/AttitudeControl/AttitudeControl.cpp):
//   (A1) q_red: the shortest rotation taking the current thrust axis R e_z onto the desired one,
//        applied to q (roll/pitch first); q_mix = q_red^-1 q_d carries the remaining yaw;
//   (A2) q_d' = q_red * (cos(w acos q_mix.w), 0, 0, sin(w asin q_mix.z)), w = MC_YAW_WEIGHT;
//   (A3) q_e = q^-1 q_d', e_q = 2 vec(canonical(q_e)); Omega_sp = K .* e_q with K_z = MC_YAW_P / w
//        (setProportionalGain's compensation), plus the yaw-rate feed-forward q^-1 e_z psi_dot;
//        each axis limited to MC_*RATE_MAX.
//  RateControl::update (src/lib/rate_control/rate_control.cpp):
//   (R1) tau = K_P (Omega_sp - Omega) + i - K_D Omega_dot, normalised torque;
//   (R2) i += f K_I e dt with f = max(0, 1 - (e / 400 deg/s)^2), the error clipped to not push an
//        axis further into the allocator's saturation, |i| <= MC_*R_INT_LIM.
//  Omega_dot is the gyro's backward difference through a second-order Butterworth at
//  IMU_DGYRO_CUTOFF (VehicleAngularVelocity).
// Normalised torque to N m (our choice; PX4's allocator maps it through the actuator
// effectiveness): tau_Nm = tau .* torque_scale_Nm, with the scale the largest torque the rotors
// can make about each axis from the identified curves (eq 1, 34-35): L F(Omega_max) about roll
// and pitch (one rotor at full speed, its opposite stopped), 2 M(Omega_max) about yaw. For the
// paper's vehicle: 1.138 N m and 0.182 N m, so MC_ROLLRATE_P = 0.15 is 0.171 N m per rad/s,
// 51.7 rad/s^2 per rad/s with Ixx = 0.0033; with the rotor lag of eq 2 (17 ms), the rate D on
// the 30 Hz derivative filter and the I, the rate loop crosses over at 69 rad/s with 75 deg of
// phase margin and rises (10-90 %) in 0.066 s: twice as fast as PX4's autotune default target
// (MC_AT_RISE_TIME 0.14 s), within its range (tests/faults/baselines_flight_test.cpp checks the
// numbers and a flown roll step against them).
#include <Eigen/Geometry>

#include "quadfault/core/baselines/butterworth2.hpp"
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/types.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core::baselines {

/// PX4 v1.14 defaults (mc_att_control_params.c, mc_rate_control_params.c, sensors), SI units.
struct Px4AttitudeGains {
  Vec3 att_p_per_s = Vec3(6.5, 6.5, 2.8);        ///< MC_ROLL_P, MC_PITCH_P, MC_YAW_P
  double yaw_weight = 0.4;                       ///< MC_YAW_WEIGHT
  Vec3 rate_max_radps = Vec3(3.839724354387525, 3.839724354387525, 3.490658503988659);  ///< MC_*RATE_MAX 220, 220, 200 deg/s
  Vec3 rate_p = Vec3(0.15, 0.15, 0.2);           ///< MC_ROLLRATE_P, MC_PITCHRATE_P, MC_YAWRATE_P (per rad/s)
  Vec3 rate_i = Vec3(0.2, 0.2, 0.1);             ///< MC_*RATE_I (per rad)
  Vec3 rate_d = Vec3(0.003, 0.003, 0.0);         ///< MC_*RATE_D (per rad/s^2)
  Vec3 rate_int_lim = Vec3(0.3, 0.3, 0.3);       ///< MC_RR_INT_LIM, MC_PR_INT_LIM, MC_YR_INT_LIM
  double dgyro_cutoff_hz = 30.0;                 ///< IMU_DGYRO_CUTOFF
  void validate() const;
};

/// The torque per unit of PX4's normalised torque (see the header): (L F_max, L F_max, 2 M_max).
[[nodiscard]] Vec3 px4_torque_scale_Nm(const VehicleParams& vehicle, const RotorCurve& rotor) noexcept;

struct Px4AttitudeInput {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();     ///< attitude estimate
  Vec3 gyro_B_radps = Vec3::Zero();                             ///< body rates
  Eigen::Quaterniond q_sp_WB = Eigen::Quaterniond::Identity();  ///< attitude set-point
  double yawspeed_ff_radps = 0.0;
  /// The allocator's saturation of the previous step, per axis (RateControl::setSaturationStatus).
  Eigen::Vector3<bool> saturated_positive = Eigen::Vector3<bool>::Constant(false);
  Eigen::Vector3<bool> saturated_negative = Eigen::Vector3<bool>::Constant(false);
};

struct Px4AttitudeOutput {
  Vec3 rate_sp_B_radps = Vec3::Zero();   ///< (A3)
  Vec3 torque_normalised = Vec3::Zero(); ///< (R1)
  Vec3 torque_B_Nm = Vec3::Zero();       ///< (R1) times the torque scale
};

class Px4AttitudeControl {
 public:
  /// Throws InvalidParameter for invalid gains, a non-positive scale or a cutoff at or above
  /// Nyquist of sample_s (the on-board period the derivative filter is designed for).
  Px4AttitudeControl(const Px4AttitudeGains& gains, const Vec3& torque_scale_Nm, double sample_s);
  void reset() noexcept;
  /// One step; false (state and out untouched) on a non-finite input or dt_s <= 0.
  [[nodiscard]] bool update(const Px4AttitudeInput& in, double dt_s, Px4AttitudeOutput& out) noexcept;
  [[nodiscard]] const Vec3& rate_integral() const noexcept { return rate_int_; }
  /// (A1)-(A3) alone.
  [[nodiscard]] Vec3 rate_setpoint(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_sp_WB,
                                   double yawspeed_ff_radps) const noexcept;

 private:
  Px4AttitudeGains g_;
  Vec3 att_gain_;  ///< att_p with the yaw component divided by the yaw weight
  Vec3 torque_scale_Nm_;
  Butterworth2<3> dgyro_filter_;
  Vec3 rate_int_ = Vec3::Zero();
  Vec3 gyro_prev_ = Vec3::Zero();
  bool have_prev_ = false;
};

}  // namespace quadfault::core::baselines
