#pragma once
// The registered gains of the three baselines (core/src/controllers/*_registration.cpp): named
// after the source's parameters (PX4's MPC_* / MC_*, Lee's k_x, k_v, k_R, k_Omega), with the
// sources' defaults, reflected by the one field mechanism (fields.hpp).
// Internal (detail/): the baselines' registrations.
#include <numbers>
#include <string_view>

#include "quadfault/core/baselines/indi_attitude.hpp"
#include "quadfault/core/baselines/px4_attitude_control.hpp"
#include "quadfault/core/baselines/px4_position_control.hpp"
#include "quadfault/core/baselines/se3_geometric.hpp"
#include "quadfault/core/fields.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core::baselines {

/// PX4 v1.14 multicopter parameters (lower case), SI units except the degrees PX4 states.
struct PidGains {
  double mpc_xy_p = 0.95, mpc_z_p = 1.0;
  double mpc_xy_vel_p_acc = 1.8, mpc_xy_vel_i_acc = 0.4, mpc_xy_vel_d_acc = 0.2;
  double mpc_z_vel_p_acc = 4.0, mpc_z_vel_i_acc = 2.0, mpc_z_vel_d_acc = 0.0;
  double mpc_xy_vel_max = 12.0, mpc_z_vel_max_up = 3.0, mpc_z_vel_max_dn = 1.5;
  double mpc_tiltmax_air_deg = 45.0, mpc_thr_min = 0.12, mpc_thr_max = 1.0, mpc_thr_xy_marg = 0.3;
  double mpc_veld_lp_hz = 5.0;
  double mc_roll_p = 6.5, mc_pitch_p = 6.5, mc_yaw_p = 2.8, mc_yaw_weight = 0.4;
  double mc_rollrate_max_deg = 220.0, mc_pitchrate_max_deg = 220.0, mc_yawrate_max_deg = 200.0;
  double mc_rollrate_p = 0.15, mc_rollrate_i = 0.2, mc_rollrate_d = 0.003, mc_rr_int_lim = 0.3;
  double mc_pitchrate_p = 0.15, mc_pitchrate_i = 0.2, mc_pitchrate_d = 0.003, mc_pr_int_lim = 0.3;
  double mc_yawrate_p = 0.2, mc_yawrate_i = 0.1, mc_yawrate_d = 0.0, mc_yr_int_lim = 0.3;
  double imu_dgyro_cutoff_hz = 30.0;

  [[nodiscard]] Px4PositionGains position() const noexcept {
    Px4PositionGains g;
    g.pos_p_per_s = Vec3(mpc_xy_p, mpc_xy_p, mpc_z_p);
    g.vel_p_per_s = Vec3(mpc_xy_vel_p_acc, mpc_xy_vel_p_acc, mpc_z_vel_p_acc);
    g.vel_i_per_s2 = Vec3(mpc_xy_vel_i_acc, mpc_xy_vel_i_acc, mpc_z_vel_i_acc);
    g.vel_d = Vec3(mpc_xy_vel_d_acc, mpc_xy_vel_d_acc, mpc_z_vel_d_acc);
    g.vel_max_xy_mps = mpc_xy_vel_max;
    g.vel_max_up_mps = mpc_z_vel_max_up;
    g.vel_max_down_mps = mpc_z_vel_max_dn;
    g.tilt_max_rad = mpc_tiltmax_air_deg * std::numbers::pi / 180.0;
    g.thrust_min = mpc_thr_min;
    g.thrust_max = mpc_thr_max;
    g.thrust_xy_margin = mpc_thr_xy_marg;
    g.vel_deriv_cutoff_hz = mpc_veld_lp_hz;
    return g;
  }
  [[nodiscard]] Px4AttitudeGains attitude() const noexcept {
    constexpr double kRad = std::numbers::pi / 180.0;
    Px4AttitudeGains g;
    g.att_p_per_s = Vec3(mc_roll_p, mc_pitch_p, mc_yaw_p);
    g.yaw_weight = mc_yaw_weight;
    g.rate_max_radps = Vec3(mc_rollrate_max_deg, mc_pitchrate_max_deg, mc_yawrate_max_deg) * kRad;
    g.rate_p = Vec3(mc_rollrate_p, mc_pitchrate_p, mc_yawrate_p);
    g.rate_i = Vec3(mc_rollrate_i, mc_pitchrate_i, mc_yawrate_i);
    g.rate_d = Vec3(mc_rollrate_d, mc_pitchrate_d, mc_yawrate_d);
    g.rate_int_lim = Vec3(mc_rr_int_lim, mc_pr_int_lim, mc_yr_int_lim);
    g.dgyro_cutoff_hz = imu_dgyro_cutoff_hz;
    return g;
  }
  /// The rules across fields in the names a user sets (the FieldDocs hold the per-field ones),
  /// then the laws' own checks, which restate them under their internal names.
  void validate() const {
    require_greater("pid", "mpc_thr_max", mpc_thr_max, "mpc_thr_min", mpc_thr_min);
    require_greater("pid", "mpc_thr_max", mpc_thr_max, "mpc_thr_xy_marg", mpc_thr_xy_marg);
    position().validate();
    attitude().validate();
  }
  template <class V>
  void visit(V& v) {
    const auto pos = Range::positive();
    const auto nonneg = Range::non_negative();
    v.number("mpc_xy_p", mpc_xy_p, Need::optional, {"1/s", pos, "MPC_XY_P: horizontal position P"});
    v.number("mpc_z_p", mpc_z_p, Need::optional, {"1/s", pos, "MPC_Z_P: vertical position P"});
    v.number("mpc_xy_vel_p_acc", mpc_xy_vel_p_acc, Need::optional, {"1/s", pos, "MPC_XY_VEL_P_ACC: horizontal velocity P"});
    v.number("mpc_xy_vel_i_acc", mpc_xy_vel_i_acc, Need::optional, {"1/s^2", nonneg, "MPC_XY_VEL_I_ACC: horizontal velocity I"});
    v.number("mpc_xy_vel_d_acc", mpc_xy_vel_d_acc, Need::optional, {"-", nonneg, "MPC_XY_VEL_D_ACC: horizontal velocity D"});
    v.number("mpc_z_vel_p_acc", mpc_z_vel_p_acc, Need::optional, {"1/s", pos, "MPC_Z_VEL_P_ACC: vertical velocity P"});
    v.number("mpc_z_vel_i_acc", mpc_z_vel_i_acc, Need::optional, {"1/s^2", nonneg, "MPC_Z_VEL_I_ACC: vertical velocity I"});
    v.number("mpc_z_vel_d_acc", mpc_z_vel_d_acc, Need::optional, {"-", nonneg, "MPC_Z_VEL_D_ACC: vertical velocity D"});
    v.number("mpc_xy_vel_max", mpc_xy_vel_max, Need::optional, {"m/s", pos, "MPC_XY_VEL_MAX: horizontal speed limit"});
    v.number("mpc_z_vel_max_up", mpc_z_vel_max_up, Need::optional, {"m/s", pos, "MPC_Z_VEL_MAX_UP: climb rate limit"});
    v.number("mpc_z_vel_max_dn", mpc_z_vel_max_dn, Need::optional, {"m/s", pos, "MPC_Z_VEL_MAX_DN: descent rate limit"});
    v.number("mpc_tiltmax_air_deg", mpc_tiltmax_air_deg, Need::optional, {"deg", Range::closed(1, 85), "MPC_TILTMAX_AIR: tilt limit"});
    v.number("mpc_thr_min", mpc_thr_min, Need::optional, {"-", Range::closed(0.01, 1), "MPC_THR_MIN: thrust floor, fraction of max thrust"});
    v.number("mpc_thr_max", mpc_thr_max, Need::optional, {"-", Range::left_open(0, 1), "MPC_THR_MAX: thrust ceiling, fraction of max thrust"});
    v.number("mpc_thr_xy_marg", mpc_thr_xy_marg, Need::optional, {"-", Range::closed(0, 0.5), "MPC_THR_XY_MARG: thrust fraction kept for horizontal control"});
    v.number("mpc_veld_lp_hz", mpc_veld_lp_hz, Need::optional, {"Hz", pos, "MPC_VELD_LP: velocity-derivative low-pass"});
    v.number("mc_roll_p", mc_roll_p, Need::optional, {"1/s", pos, "MC_ROLL_P: roll attitude P"});
    v.number("mc_pitch_p", mc_pitch_p, Need::optional, {"1/s", pos, "MC_PITCH_P: pitch attitude P"});
    v.number("mc_yaw_p", mc_yaw_p, Need::optional, {"1/s", pos, "MC_YAW_P: yaw attitude P"});
    v.number("mc_yaw_weight", mc_yaw_weight, Need::optional, {"-", Range::closed(0.01, 1), "MC_YAW_WEIGHT: yaw against roll/pitch priority"});
    v.number("mc_rollrate_max_deg", mc_rollrate_max_deg, Need::optional, {"deg/s", pos, "MC_ROLLRATE_MAX"});
    v.number("mc_pitchrate_max_deg", mc_pitchrate_max_deg, Need::optional, {"deg/s", pos, "MC_PITCHRATE_MAX"});
    v.number("mc_yawrate_max_deg", mc_yawrate_max_deg, Need::optional, {"deg/s", pos, "MC_YAWRATE_MAX"});
    v.number("mc_rollrate_p", mc_rollrate_p, Need::optional, {"1/(rad/s)", pos, "MC_ROLLRATE_P (normalised torque)"});
    v.number("mc_rollrate_i", mc_rollrate_i, Need::optional, {"1/rad", nonneg, "MC_ROLLRATE_I"});
    v.number("mc_rollrate_d", mc_rollrate_d, Need::optional, {"1/(rad/s^2)", nonneg, "MC_ROLLRATE_D"});
    v.number("mc_rr_int_lim", mc_rr_int_lim, Need::optional, {"-", nonneg, "MC_RR_INT_LIM: roll-rate integrator limit"});
    v.number("mc_pitchrate_p", mc_pitchrate_p, Need::optional, {"1/(rad/s)", pos, "MC_PITCHRATE_P (normalised torque)"});
    v.number("mc_pitchrate_i", mc_pitchrate_i, Need::optional, {"1/rad", nonneg, "MC_PITCHRATE_I"});
    v.number("mc_pitchrate_d", mc_pitchrate_d, Need::optional, {"1/(rad/s^2)", nonneg, "MC_PITCHRATE_D"});
    v.number("mc_pr_int_lim", mc_pr_int_lim, Need::optional, {"-", nonneg, "MC_PR_INT_LIM: pitch-rate integrator limit"});
    v.number("mc_yawrate_p", mc_yawrate_p, Need::optional, {"1/(rad/s)", pos, "MC_YAWRATE_P (normalised torque)"});
    v.number("mc_yawrate_i", mc_yawrate_i, Need::optional, {"1/rad", nonneg, "MC_YAWRATE_I"});
    v.number("mc_yawrate_d", mc_yawrate_d, Need::optional, {"1/(rad/s^2)", nonneg, "MC_YAWRATE_D"});
    v.number("mc_yr_int_lim", mc_yr_int_lim, Need::optional, {"-", nonneg, "MC_YR_INT_LIM: yaw-rate integrator limit"});
    v.number("imu_dgyro_cutoff_hz", imu_dgyro_cutoff_hz, Need::optional, {"Hz", Range::left_open(0, 200), "IMU_DGYRO_CUTOFF: gyro-derivative low-pass"});
  }
};

/// Lee's position-loop gains (eq 15), the fields of se3 and of indi's outer loop; each law says in
/// its meanings what they are to it.
template <class V>
void visit_position_gains(V& v, Se3Gains& g, std::string_view kx_meaning, std::string_view kv_meaning) {
  v.vector("kx_per_s2", g.kx_per_s2, Need::optional, {"1/s^2", Range::positive(), kx_meaning});
  v.vector("kv_per_s", g.kv_per_s, Need::optional, {"1/s", Range::positive(), kv_meaning});
}

/// Lee's gains per unit mass / inertia (RotorPy's defaults).
struct Se3RegisteredGains {
  Se3Gains law;
  void validate() const { law.validate(); }
  template <class V>
  void visit(V& v) {
    visit_position_gains(v, law, "K_x / m: position gain (eq 15)", "K_v / m: velocity gain (eq 15)");
    v.number("kr_per_s2", law.kr_per_s2, Need::optional, {"1/s^2", Range::positive(), "k_R / J: attitude gain (eq 16)"});
    v.number("komega_per_s", law.komega_per_s, Need::optional, {"1/s", Range::positive(), "k_Omega / J: rate gain (eq 16)"});
  }
};

/// INDI: Lee's position loop (the outer loop, see indi_registration.cpp) and the INDI rate loop.
struct IndiRegisteredGains {
  Se3Gains outer;
  IndiGains inner;
  void validate() const {
    outer.validate();
    inner.validate();
  }
  template <class V>
  void visit(V& v) {
    visit_position_gains(v, outer, "outer loop K_x / m (Lee eq 15)", "outer loop K_v / m (Lee eq 15)");
    v.vector("att_p_per_s2", inner.att_p_per_s2, Need::optional, {"1/s^2", Range::positive(), "nu: attitude-error gain (Smeur eq 19)"});
    v.vector("rate_d_per_s", inner.rate_d_per_s, Need::optional, {"1/s", Range::non_negative(), "nu: rate-damping gain (Smeur eq 19)"});
    v.number("filter_cutoff_hz", inner.filter_cutoff_hz, Need::optional, {"Hz", Range::left_open(0, 200), "Butterworth cutoff on gyro and rotor speeds"});
  }
};

}  // namespace quadfault::core::baselines
