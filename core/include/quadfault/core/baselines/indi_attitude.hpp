#pragma once
// Incremental nonlinear dynamic inversion of the rate loop: E. J. J. Smeur, Q. P. Chu,
// G. C. H. E. de Croon, "Adaptive incremental nonlinear dynamic inversion for attitude control of
// micro air vehicles", JGCD 39(3) 2016 (equation numbers are that paper's), as Paparazzi's
// stabilization_indi_simple.c runs it, with the control effectiveness from this vehicle's rotor
// curves instead of a hand-tuned constant:
//  (8)-(10)  Omega' = Omega'_0 + G (u - u_0): the angular acceleration is incremented from the
//            last measured one by the effectiveness times the actuator increment;
//  (11)      u_c = u_f + G^-1 (nu - Omega'_f);
//  (section III.B) Omega'_f: the backward difference of the gyro through a second-order
//            Butterworth low-pass; u_f: the measured rotor speeds through the same filter, so
//            that both carry the same delay (Paparazzi: Butterworth2LowPass at FILT_CUTOFF);
//  (19)      nu = K_att e_q - K_rate (Omega - Omega_ff) + Omega'_ff, e_q = 2 vec(q^-1 q_d) (P on the
//            quaternion error plus rate damping, Paparazzi's reference_acceleration gains).
// u is the four rotor speeds (RPM, eq 1 order). G is 4 x 4: rows 1-3 the angular acceleration per
// RPM (eq 1 torques over J with the slopes of eq 34-35 at the filtered speeds), row 4 the thrust
// per RPM; the fourth channel asks for the collective thrust increment T_c - sum F(u_f), so the
// thrust is met through the same linearisation. The rotor-inertia term G2 of the paper (yaw spin-up
// torque) is left out: the plant has no rotor inertia. Not adaptive (section IV's LMS is off).
#include <Eigen/Geometry>

#include "quadfault/core/baselines/butterworth2.hpp"
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/core/types.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core::baselines {

/// Defaults: nu's gains equal SE(3)'s k_R = 544, k_Omega = 46.64 per unit inertia, so both laws
/// share the nominal attitude dynamics (omega_n 23.3 rad/s, zeta 1) and differ in how they meet nu.
struct IndiGains {
  Vec3 att_p_per_s2 = Vec3::Constant(544.0);  ///< K_att (rad/s^2 per rad)
  Vec3 rate_d_per_s = Vec3::Constant(46.64);  ///< K_rate (rad/s^2 per rad/s)
  double filter_cutoff_hz = 20.0;             ///< second-order Butterworth on gyro and rotors
  void validate() const;
};

struct IndiInput {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Vec3 gyro_B_radps = Vec3::Zero();
  Vec4 rotor_speed_rpm = Vec4::Zero();        ///< measured (telemetry), eq 1 order
  Eigen::Quaterniond q_d_WB = Eigen::Quaterniond::Identity();
  double thrust_N = 0.0;                      ///< collective thrust command
  Vec3 omega_ff_B_radps = Vec3::Zero();
  Vec3 omega_dot_ff_B_radps2 = Vec3::Zero();
};

struct IndiOutput {
  Vec4 rotor_speed_rpm = Vec4::Zero();        ///< u_c of (11), clamped to the speed limits
  Vec3 nu_B_radps2 = Vec3::Zero();            ///< (19)
  Vec3 angular_accel_f_B_radps2 = Vec3::Zero(); ///< Omega'_f
};

class IndiAttitude {
 public:
  /// Throws InvalidParameter for invalid gains, vehicle or rotor, or a cutoff at or above the
  /// Nyquist frequency of sample_s.
  IndiAttitude(const IndiGains& gains, const VehicleParams& nominal, const RotorCurve& rotor, double sample_s);
  /// The filters restart on the next measurement.
  void reset() noexcept { started_ = false; }
  /// One step; false (state and out untouched) on a non-finite input, dt_s <= 0 or a singular G.
  [[nodiscard]] bool update(const IndiInput& in, double dt_s, IndiOutput& out) noexcept;
  /// G of the header at rotor speeds u (RPM).
  [[nodiscard]] Eigen::Matrix4d effectiveness(const Vec4& speed_rpm) const noexcept;

 private:
  IndiGains g_;
  Vec3 inertia_kgm2_;
  double arm_m_;
  RotorCurve rotor_;
  Butterworth2Coeffs coeffs_;
  Butterworth2<3> gyro_filter_;
  Butterworth2<4> rotor_filter_;
  bool started_ = false;
};

}  // namespace quadfault::core::baselines
