#include "quadfault/core/baselines/indi_attitude.hpp"

#include <algorithm>
#include <cmath>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core::baselines {

void IndiGains::validate() const {
  constexpr std::string_view kOwner = "indi";
  for (int i = 0; i < 3; ++i) {
    require_positive(kOwner, "att_p_per_s2", att_p_per_s2[i]);
    require_non_negative(kOwner, "rate_d_per_s", rate_d_per_s[i]);
  }
  require_positive(kOwner, "filter_cutoff_hz", filter_cutoff_hz);
}

IndiAttitude::IndiAttitude(const IndiGains& gains, const VehicleParams& nominal, const RotorCurve& rotor,
                           double sample_s)
    : g_((gains.validate(), gains)),
      inertia_kgm2_((nominal.validate(), nominal.inertia_kgm2)),
      arm_m_(nominal.arm_m),
      rotor_((rotor.validate(), rotor)) {
  require_positive("indi", "sample_s", sample_s);
  if (!(g_.filter_cutoff_hz < 0.5 / sample_s))
    fail_parameter("indi", "filter_cutoff_hz", g_.filter_cutoff_hz, "must be below the on-board Nyquist frequency");
  coeffs_ = Butterworth2Coeffs::low_pass(g_.filter_cutoff_hz, sample_s);
  gyro_filter_ = Butterworth2<3>(coeffs_);
  rotor_filter_ = Butterworth2<4>(coeffs_);
}

Eigen::Matrix4d IndiAttitude::effectiveness(const Vec4& u) const noexcept {
  // Slopes of eq 34-35: dF/dOmega = eF kF Omega^(eF-1), dM/dOmega = eM kM Omega^(eM-1).
  Vec4 df, dm;
  for (int i = 0; i < 4; ++i) {
    const double w = std::max(u[i], rotor_.min_speed_rpm);
    df[i] = rotor_.thrust_slope_N_per_rpm(w);
    dm[i] = rotor_.torque_slope_Nm_per_rpm(w);
  }
  const double lx = arm_m_ / inertia_kgm2_.x(), ly = arm_m_ / inertia_kgm2_.y(), iz = 1.0 / inertia_kgm2_.z();
  Eigen::Matrix4d g;
  // Eq 1: roll (F4 - F2) L, pitch (F3 - F1) L, yaw M1 - M2 + M3 - M4, thrust sum F.
  g << 0.0, -lx * df[1], 0.0, lx * df[3],
      -ly * df[0], 0.0, ly * df[2], 0.0,
      iz * dm[0], -iz * dm[1], iz * dm[2], -iz * dm[3],
      df[0], df[1], df[2], df[3];
  return g;
}

bool IndiAttitude::update(const IndiInput& in, double dt_s, IndiOutput& out) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !finite_nonzero(in.q_WB) || !finite_nonzero(in.q_d_WB) ||
      !in.gyro_B_radps.allFinite() ||
      !in.rotor_speed_rpm.allFinite() || !std::isfinite(in.thrust_N) || !in.omega_ff_B_radps.allFinite() ||
      !in.omega_dot_ff_B_radps2.allFinite())
    return false;
  // Section III.B: the same filter on the gyro and the measured rotor speeds.
  Butterworth2<3> gyro_filter = gyro_filter_;
  Butterworth2<4> rotor_filter = rotor_filter_;
  if (!started_) {
    gyro_filter.reset(in.gyro_B_radps);
    rotor_filter.reset(in.rotor_speed_rpm);
  }
  const Vec3 gyro_prev = gyro_filter.output();
  const Vec3 gyro_f = gyro_filter.update(in.gyro_B_radps);
  const Vec4 u_f = rotor_filter.update(in.rotor_speed_rpm);
  const Vec3 accel_f = (gyro_f - gyro_prev) / dt_s;

  // (19): angular acceleration demand.
  const Eigen::Quaterniond q_e = short_way(in.q_WB.normalized().conjugate() * in.q_d_WB.normalized());
  const Vec3 e_q = 2.0 * q_e.vec();
  const Vec3 nu = g_.att_p_per_s2.cwiseProduct(e_q) -
                  g_.rate_d_per_s.cwiseProduct(in.gyro_B_radps - in.omega_ff_B_radps) + in.omega_dot_ff_B_radps2;

  // (11): increment from the filtered actuator state.
  const Eigen::Matrix4d g = effectiveness(u_f);
  Eigen::Matrix4d g_inv;
  bool invertible = false;
  g.computeInverseWithCheck(g_inv, invertible, 1e-30);
  if (!invertible) return false;
  double thrust_f_N = 0.0;
  for (int i = 0; i < 4; ++i) thrust_f_N += rotor_.thrust_N(std::max(u_f[i], 0.0));
  Vec4 demand;
  demand << nu - accel_f, in.thrust_N - thrust_f_N;
  const Vec4 u_c = rotor_.clamp_rpm(u_f + g_inv * demand);
  if (!u_c.allFinite()) return false;

  gyro_filter_ = gyro_filter;
  rotor_filter_ = rotor_filter;
  started_ = true;
  out.rotor_speed_rpm = u_c;
  out.nu_B_radps2 = nu;
  out.angular_accel_f_B_radps2 = accel_f;
  return true;
}

}  // namespace quadfault::core::baselines
