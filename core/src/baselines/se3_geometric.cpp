#include "quadfault/core/baselines/se3_geometric.hpp"

#include <cmath>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core::baselines {

namespace {
using Mat3 = Eigen::Matrix3d;

/// The vee map: the vector of a skew-symmetric matrix, (S32, S13, S21).
Vec3 vee(const Mat3& s) noexcept { return Vec3(s(2, 1), s(0, 2), s(1, 0)); }

bool finite_input(const Se3PositionInput& in) noexcept {
  return in.pos_W_m.allFinite() && in.vel_W_mps.allFinite() && in.pos_d_W_m.allFinite() && in.vel_d_W_mps.allFinite() &&
         in.acc_d_W_mps2.allFinite() && in.jerk_d_W_mps3.allFinite() && in.snap_d_W_mps4.allFinite() &&
         std::isfinite(in.yaw_d_rad) && std::isfinite(in.yaw_rate_d_radps);
}
}  // namespace

void Se3Gains::validate() const {
  constexpr std::string_view kOwner = "se3";
  for (int i = 0; i < 3; ++i) {
    require_positive(kOwner, "kx_per_s2", kx_per_s2[i]);
    require_positive(kOwner, "kv_per_s", kv_per_s[i]);
  }
  require_positive(kOwner, "kr_per_s2", kr_per_s2);
  require_positive(kOwner, "komega_per_s", komega_per_s);
}

Se3Position::Se3Position(const Se3Gains& gains, double mass_kg, double gravity_mps2)
    : g_((gains.validate(), gains)), mass_kg_(mass_kg), gravity_mps2_(gravity_mps2) {
  require_positive("se3", "mass_kg", mass_kg);
  require_positive("se3", "gravity_mps2", gravity_mps2);
}

bool Se3Position::update(const Se3PositionInput& in, Se3PositionOutput& out) const noexcept {
  if (!finite_input(in)) return false;
  // (11)-(12), (15): the desired force per unit mass a_d = F_d / m.
  const Vec3 e_x = in.pos_W_m - in.pos_d_W_m;
  const Vec3 e_v = in.vel_W_mps - in.vel_d_W_mps;
  const Vec3 a_d = -g_.kx_per_s2.cwiseProduct(e_x) - g_.kv_per_s.cwiseProduct(e_v) +
                   gravity_mps2_ * Vec3::UnitZ() + in.acc_d_W_mps2;
  const double f = a_d.norm();
  if (!(f > 1e-9) || !std::isfinite(f)) return false;
  // (18)-(19): R_d from the force direction and the heading.
  const Vec3 b3d = a_d / f;
  const Vec3 b1c(std::cos(in.yaw_d_rad), std::sin(in.yaw_d_rad), 0.0);
  const Vec3 b2d_raw = b3d.cross(b1c);
  const double b2d_norm = b2d_raw.norm();
  if (!(b2d_norm > 1e-9)) return false;  // thrust along the heading: R_d undefined
  const Vec3 b2d = b2d_raw / b2d_norm;
  const Vec3 b1d = b2d.cross(b3d);
  Mat3 r_d;
  r_d << b1d, b2d, b3d;
  // (20) by differential flatness: b3d' and b3d'' from the reference jerk and snap.
  const double f_dot = b3d.dot(in.jerk_d_W_mps3);
  const Vec3 b3d_dot = (in.jerk_d_W_mps3 - f_dot * b3d) / f;
  const double f_ddot = b3d_dot.dot(in.jerk_d_W_mps3) + b3d.dot(in.snap_d_W_mps4);
  const Vec3 b3d_ddot = (in.snap_d_W_mps4 - f_ddot * b3d - 2.0 * f_dot * b3d_dot) / f;
  // R_d' = R_d Omega^: b3d' = R_d (q, -p, 0) gives p, q; b2d . b1c = 0 differentiated once
  // (b2d' = -r b1d + p b3d) gives r, twice gives r'.
  const double yaw_rate = in.yaw_rate_d_radps;
  const Vec3 b1c_dot = yaw_rate * Vec3(-b1c.y(), b1c.x(), 0.0);
  const Vec3 b1c_ddot = -yaw_rate * yaw_rate * b1c;
  const double b1d_b1c = b1d.dot(b1c);  // > 0 while the tilt is below 90 deg
  if (!(b1d_b1c > 1e-9)) return false;
  const double p = -b2d.dot(b3d_dot), q = b1d.dot(b3d_dot);
  const double r = (p * b3d.dot(b1c) + b2d.dot(b1c_dot)) / b1d_b1c;
  const Vec3 omega_d(p, q, r);
  // b3d'' = R_d (alpha x e3 + Omega x (Omega x e3)), alpha x e3 = (alpha_y, -alpha_x, 0).
  const Vec3 c = r_d.transpose() * b3d_ddot - omega_d.cross(omega_d.cross(Vec3::UnitZ()));
  const double alpha_x = -c.y(), alpha_y = c.x();
  const Vec3 b2d_dot = -r * b1d + p * b3d;
  const Vec3 centripetal_e2 = r_d * omega_d.cross(omega_d.cross(Vec3::UnitY()));
  const double alpha_z = (alpha_x * b3d.dot(b1c) + centripetal_e2.dot(b1c) + 2.0 * b2d_dot.dot(b1c_dot) +
                          b2d.dot(b1c_ddot)) / b1d_b1c;
  out.q_d_WB = Eigen::Quaterniond(r_d).normalized();
  out.thrust_N = mass_kg_ * f;
  out.omega_d_Bd_radps = omega_d;
  out.omega_dot_d_Bd_radps2 = Vec3(alpha_x, alpha_y, alpha_z);
  return true;
}

Se3Attitude::Se3Attitude(const Se3Gains& gains, const Vec3& inertia_kgm2)
    : g_((gains.validate(), gains)), inertia_kgm2_(inertia_kgm2) {
  for (int i = 0; i < 3; ++i) require_positive("se3", "inertia_kgm2", inertia_kgm2[i]);
}

bool Se3Attitude::update(const Se3AttitudeInput& in, Se3AttitudeOutput& out) const noexcept {
  if (!finite_nonzero(in.q_WB) || !finite_nonzero(in.q_d_WB) || !in.gyro_B_radps.allFinite() ||
      !std::isfinite(in.thrust_N) || !in.omega_d_Bd_radps.allFinite() || !in.omega_dot_d_Bd_radps2.allFinite())
    return false;
  const Mat3 r = in.q_WB.normalized().toRotationMatrix();
  const Mat3 r_d = in.q_d_WB.normalized().toRotationMatrix();
  const Mat3 rt_rd = r.transpose() * r_d;
  const Vec3& omega = in.gyro_B_radps;
  // (21)-(22)
  const Vec3 e_r = 0.5 * vee(r_d.transpose() * r - rt_rd);
  const Vec3 omega_d_B = rt_rd * in.omega_d_Bd_radps;
  const Vec3 e_omega = omega - omega_d_B;
  // (16): PD per unit inertia, gyroscopic cancellation and the R_d feed-forward (the terms of
  // feedforward_in_body, summed here in eq 16's order).
  const Vec3 j_omega = inertia_kgm2_.cwiseProduct(omega);
  const Vec3 accel = -g_.kr_per_s2 * e_r - g_.komega_per_s * e_omega - omega.cross(omega_d_B) +
                     rt_rd * in.omega_dot_d_Bd_radps2;
  out.torque_B_Nm = inertia_kgm2_.cwiseProduct(accel) + omega.cross(j_omega);
  // (17): the thrust along the current body axis.
  out.thrust_N = in.thrust_N * (r_d.col(2).dot(r.col(2)));
  out.e_R_B_rad = e_r;
  out.e_Omega_B_radps = e_omega;
  return true;
}

}  // namespace quadfault::core::baselines
