#include "quadfault/core/baselines/px4_attitude_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core::baselines {

namespace {
using Quat = Eigen::Quaterniond;
}  // namespace

void Px4AttitudeGains::validate() const {
  constexpr std::string_view kOwner = "pid";
  for (int i = 0; i < 3; ++i) {
    require_positive(kOwner, "att_p_per_s", att_p_per_s[i]);
    require_positive(kOwner, "rate_max_radps", rate_max_radps[i]);
    require_positive(kOwner, "rate_p", rate_p[i]);
    require_non_negative(kOwner, "rate_i", rate_i[i]);
    require_non_negative(kOwner, "rate_d", rate_d[i]);
    require_non_negative(kOwner, "rate_int_lim", rate_int_lim[i]);
  }
  require_in_range(kOwner, "yaw_weight", yaw_weight, 0.01, 1.0);
  require_positive(kOwner, "dgyro_cutoff_hz", dgyro_cutoff_hz);
}

Vec3 px4_torque_scale_Nm(const VehicleParams& vehicle, const RotorCurve& rotor) noexcept {
  const double roll_pitch = vehicle.arm_m * rotor.thrust_N(rotor.max_speed_rpm);
  return Vec3(roll_pitch, roll_pitch, 2.0 * rotor.torque_Nm(rotor.max_speed_rpm));
}

Px4AttitudeControl::Px4AttitudeControl(const Px4AttitudeGains& gains, const Vec3& torque_scale_Nm,
                                       double sample_s)
    : g_((gains.validate(), gains)),
      att_gain_(gains.att_p_per_s.x(), gains.att_p_per_s.y(), gains.att_p_per_s.z() / gains.yaw_weight),
      torque_scale_Nm_(torque_scale_Nm) {
  constexpr std::string_view kOwner = "pid";
  for (int i = 0; i < 3; ++i) require_positive(kOwner, "torque_scale_Nm", torque_scale_Nm[i]);
  require_positive(kOwner, "sample_s", sample_s);
  if (!(g_.dgyro_cutoff_hz < 0.5 / sample_s))
    fail_parameter(kOwner, "dgyro_cutoff_hz", g_.dgyro_cutoff_hz, "must be below the on-board Nyquist frequency");
  dgyro_filter_ = Butterworth2<3>(Butterworth2Coeffs::low_pass(g_.dgyro_cutoff_hz, sample_s));
}

void Px4AttitudeControl::reset() noexcept {
  rate_int_.setZero();
  dgyro_filter_.reset(Vec3::Zero());
  have_prev_ = false;
}

Vec3 Px4AttitudeControl::rate_setpoint(const Quat& q_in, const Quat& q_sp_in, double yawspeed_ff) const noexcept {
  const Quat q = q_in.normalized();
  const Quat qd = q_sp_in.normalized();
  // (A1) reduced attitude: tilt the current thrust axis onto the desired one, yaw untouched.
  const Vec3 e_z = q * Vec3::UnitZ();
  const Vec3 e_z_d = qd * Vec3::UnitZ();
  Quat qd_red = Quat::FromTwoVectors(e_z, e_z_d);
  if (std::abs(qd_red.x()) > 1.0 - 1e-5 || std::abs(qd_red.y()) > 1.0 - 1e-5)
    qd_red = qd;  // thrust axes opposite: full attitude control
  else
    qd_red = qd_red * q;
  // (A2) the remaining yaw, scaled by the yaw weight.
  Quat q_mix = short_way(qd_red.conjugate() * qd);
  const double w = std::clamp(q_mix.w(), -1.0, 1.0);
  const double z = std::clamp(q_mix.z(), -1.0, 1.0);
  const Quat q_yaw(std::cos(g_.yaw_weight * std::acos(w)), 0.0, 0.0, std::sin(g_.yaw_weight * std::asin(z)));
  const Quat qd_weighted = qd_red * q_yaw;
  // (A3) P on 2 vec(q_e), yaw-rate feed-forward about the world z axis, rate limits.
  const Quat qe = short_way(q.conjugate() * qd_weighted);
  Vec3 rate_sp = (2.0 * qe.vec()).cwiseProduct(att_gain_);
  rate_sp += (q.conjugate() * Vec3::UnitZ()) * yawspeed_ff;
  return rate_sp.cwiseMax(-g_.rate_max_radps).cwiseMin(g_.rate_max_radps);
}

bool Px4AttitudeControl::update(const Px4AttitudeInput& in, double dt_s, Px4AttitudeOutput& out) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s) || !finite_nonzero(in.q_WB) || !finite_nonzero(in.q_sp_WB) ||
      !in.gyro_B_radps.allFinite() || !std::isfinite(in.yawspeed_ff_radps))
    return false;
  const Vec3 rate_sp = rate_setpoint(in.q_WB, in.q_sp_WB, in.yawspeed_ff_radps);

  // Gyro derivative: backward difference, then the second-order low-pass.
  Butterworth2<3> filter = dgyro_filter_;
  const Vec3 raw_accel = have_prev_ ? Vec3((in.gyro_B_radps - gyro_prev_) / dt_s) : Vec3::Zero();
  const Vec3 angular_accel = filter.update(raw_accel);

  // (R1) PID with the derivative on the measurement.
  Vec3 rate_err = rate_sp - in.gyro_B_radps;
  const Vec3 torque = g_.rate_p.cwiseProduct(rate_err) + rate_int_ - g_.rate_d.cwiseProduct(angular_accel);
  if (!torque.allFinite()) return false;

  // (R2) integral with saturation clipping, the I-factor and the limit.
  Vec3 rate_int = rate_int_;
  constexpr double kIFactorRate = 400.0 * std::numbers::pi / 180.0;
  for (int i = 0; i < 3; ++i) {
    if (in.saturated_positive[i]) rate_err[i] = std::min(rate_err[i], 0.0);
    if (in.saturated_negative[i]) rate_err[i] = std::max(rate_err[i], 0.0);
    const double ratio = rate_err[i] / kIFactorRate;
    const double i_factor = std::max(0.0, 1.0 - ratio * ratio);
    const double next = rate_int[i] + i_factor * g_.rate_i[i] * rate_err[i] * dt_s;
    if (std::isfinite(next)) rate_int[i] = std::clamp(next, -g_.rate_int_lim[i], g_.rate_int_lim[i]);
  }

  rate_int_ = rate_int;
  dgyro_filter_ = filter;
  gyro_prev_ = in.gyro_B_radps;
  have_prev_ = true;
  out.rate_sp_B_radps = rate_sp;
  out.torque_normalised = torque;
  out.torque_B_Nm = torque.cwiseProduct(torque_scale_Nm_);
  return true;
}

}  // namespace quadfault::core::baselines
