// The three baseline laws (core/include/quadfault/core/baselines/) against values derived by hand
// for the paper's vehicle: m = 0.547 kg, J = diag(0.0033, 0.0033, 0.0058) kg m^2, L = 0.2 m,
// eq 34: F = 2.56e-5 Omega^1.37 (RPM), so F(8000) = 5.6947 N, T_max = 4 F(8000) = 22.7789 N,
// hover 2784.75 RPM, PX4 hover thrust fraction th = m g / T_max = 0.235572.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "quadfault/core/baselines/butterworth2.hpp"
#include "quadfault/core/baselines/indi_attitude.hpp"
#include "quadfault/core/baselines/px4_attitude_control.hpp"
#include "quadfault/core/baselines/px4_position_control.hpp"
#include "quadfault/core/baselines/se3_geometric.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/validation.hpp"
#include "thrown.hpp"

namespace qc = quadfault::core;
namespace qb = quadfault::core::baselines;
using Quat = Eigen::Quaterniond;

namespace {
constexpr double kMass = 0.547, kG = 9.81;
const qc::RotorCurve kRotor{};
double max_thrust_N() { return 4.0 * kRotor.thrust_N(kRotor.max_speed_rpm); }
Quat about(const qc::Vec3& axis, double angle_rad) { return Quat(Eigen::AngleAxisd(angle_rad, axis.normalized())); }
/// A circle of radius 1 m at height 1 m, w rad/s, yaw rate yaw_rate_radps, at t: x_d = (cos wt,
/// sin wt, 1) and its derivatives to snap (for the flatness feed-forward tests).
qc::Reference circle_at(double t, double w, double yaw_rate_radps) {
  const double c = std::cos(w * t), s = std::sin(w * t);
  qc::Reference ref;
  ref.pos_W_m = qc::Vec3(c, s, 1.0);
  ref.vel_W_mps = qc::Vec3(-w * s, w * c, 0.0);
  ref.acc_W_mps2 = qc::Vec3(-w * w * c, -w * w * s, 0.0);
  ref.jerk_W_mps3 = qc::Vec3(w * w * w * s, -w * w * w * c, 0.0);
  ref.snap_W_mps4 = qc::Vec3(w * w * w * w * c, w * w * w * w * s, 0.0);
  ref.yaw_rad = yaw_rate_radps * t;
  ref.yaw_rate_radps = yaw_rate_radps;
  return ref;
}
}  // namespace

// ---------------------------------------------------------------- second-order Butterworth
TEST(Butterworth2, UnitDcGainAndMinus3dBAtTheCutoff) {
  // A Butterworth low-pass has |H(j w_c)|^2 = 1/2; with the pre-warped bilinear transform the
  // discrete filter keeps that exactly at fc. Steady-state amplitude of a sine at fc = 20 Hz,
  // sampled at 500 Hz, after 2 s of transient (poles at |z| = 0.84, gone to 1e-150).
  const double dt = 0.002, fc = 20.0;
  qb::Butterworth2<1> f(qb::Butterworth2Coeffs::low_pass(fc, dt));
  f.reset(Eigen::Matrix<double, 1, 1>::Constant(0.0));
  double peak = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double y = f.update(Eigen::Matrix<double, 1, 1>::Constant(std::sin(2.0 * std::numbers::pi * fc * k * dt)))(0);
    if (k >= 1000) peak = std::max(peak, std::abs(y));
  }
  // Sampling at 25 points per period finds the peak within 1 - cos(pi/25) = 0.8 %.
  EXPECT_NEAR(peak, std::sqrt(0.5), 0.008 * std::sqrt(0.5));
  EXPECT_LE(peak, std::sqrt(0.5) + 1e-9);
  // DC: reset on a value holds it exactly; a step settles to it.
  f.reset(Eigen::Matrix<double, 1, 1>::Constant(3.0));
  EXPECT_NEAR(f.update(Eigen::Matrix<double, 1, 1>::Constant(3.0))(0), 3.0, 1e-14);
  f.reset(Eigen::Matrix<double, 1, 1>::Constant(0.0));
  double y = 0.0;
  for (int k = 0; k < 1000; ++k) y = f.update(Eigen::Matrix<double, 1, 1>::Constant(1.0))(0);
  EXPECT_NEAR(y, 1.0, 1e-12);
}

// ---------------------------------------------------------------- PX4 position control
TEST(Px4Position, HoverAtTheSetPointIsExactlyMgLevel) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  EXPECT_NEAR(pc.hover_thrust(), 0.2355717, 1e-7);
  qb::Px4PositionInput in;
  in.pos_W_m = in.pos_sp_W_m = qc::Vec3(1, 2, 3);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // (P3): a_sp = 0, z_B = e_z, t = th, thrust = th T_max = m g.
  EXPECT_NEAR(out.thrust_N, kMass * kG, 1e-12);
  EXPECT_NEAR(out.q_sp_WB.angularDistance(Quat::Identity()), 0.0, 1e-12);
}

TEST(Px4Position, OneStepOfOneMetreAlongXMatchesHandValues) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.pos_sp_W_m = qc::Vec3(1, 0, 0);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // (P1) v_sp,x = 0.95; (P2) a_sp,x = 1.8 * 0.95 = 1.71 (no derivative on the first step);
  // (P3) tilt = atan(1.71 / 9.81) = 0.172578 rad about +y (Z up: +x acceleration pitches the
  // thrust axis towards +x), thrust = m sqrt(9.81^2 + 1.71^2) = 5.446983 N.
  EXPECT_NEAR(out.acc_sp_W_mps2.x(), 1.71, 1e-12);
  EXPECT_NEAR(out.thrust_N, 5.446983044016, 1e-9);
  EXPECT_NEAR(out.q_sp_WB.angularDistance(about(qc::Vec3::UnitY(), 0.172577961232)), 0.0, 1e-9);
  // (P6) i_v,x = 0.4 * 0.95 * 0.02 = 0.0076 (no saturation, so (P5) removes nothing).
  EXPECT_NEAR(pc.velocity_integral_W_mps2().x(), 0.0076, 1e-15);
  EXPECT_EQ(pc.velocity_integral_W_mps2().z(), 0.0);
}

TEST(Px4Position, TiltLimitAndHorizontalTrackingAntiWindup) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.pos_sp_W_m = qc::Vec3(10, 0, 0);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // v_sp = 9.5 (< 12 m/s), a_sp,x = 17.1: atan(17.1 / 9.81) = 60.2 deg, limited to 45 deg, so
  // t_sp = th (1, 0, 1) and the limited acceleration is th g / th = 9.81. (P5):
  // e_v,x = 9.5 - (2 / 1.8)(17.1 - 9.81) = 1.4, i_v,x = 0.4 * 1.4 * 0.02 = 0.0112.
  EXPECT_NEAR(out.q_sp_WB.angularDistance(about(qc::Vec3::UnitY(), std::numbers::pi / 4)), 0.0, 1e-12);
  EXPECT_NEAR(out.thrust_N, kMass * kG * std::numbers::sqrt2, 1e-12);
  EXPECT_NEAR(pc.velocity_integral_W_mps2().x(), 0.0112, 1e-15);
}

// PX4 PR #19962: the tracking anti-windup (P5) runs only while the thrust produces less horizontal
// acceleration than demanded. With a_z > 0 and no limit active it produces more, and the integral
// must then grow by K_vi e_v dt alone (run unconditionally, the correction reverses and a payload
// in a steady wind leaves a position offset).
TEST(Px4Position, HorizontalAntiWindupRunsOnlyWhenTheThrustFallsShort) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.pos_sp_W_m = qc::Vec3(1, 0, 0);
  in.acc_ff_W_mps2 = qc::Vec3(0, 0, 3);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // a_sp = (1.71, 0, 3); z_B from (1.71, 0, g): tilt 0.1726 rad < 45 deg; t = (3 + g) th / g / cos,
  // so the produced a_x = t sin g / th = (3 + g) 1.71 / g = 2.233 > 1.71: no limit, (P5) off, and
  // i_v,x = 0.4 * 0.95 * 0.02 = 0.0076 (unconditionally it would be 0.4 (0.95 + (2 / 1.8) 0.523) 0.02 = 0.01225).
  EXPECT_NEAR(out.acc_sp_W_mps2.x(), 1.71, 1e-12);
  EXPECT_NEAR(pc.velocity_integral_W_mps2().x(), 0.0076, 1e-15);
  EXPECT_EQ(pc.velocity_integral_W_mps2().y(), 0.0);
}

// MPC_THR_XY_MARG (PX4 PR #18205): a saturated vertical demand keeps 0.3 of the thrust for the
// horizontal, where clamping t_z at t_max first would leave none.
TEST(Px4Position, SaturatedClimbKeepsTheHorizontalMargin) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.acc_ff_W_mps2 = qc::Vec3(3, 0, 40);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // a_sp = (3, 0, 40): tilt atan(3 / g) = 0.2967 rad, t = 49.81 th / g / cos = 1.2508, so
  // t_xy = 0.3657 and t_z = 1.1961. Allocated to xy: min(0.3657, 0.3) = 0.3, t_z <= sqrt(1 - 0.09);
  // then |t_xy| <= sqrt(1 - t_z^2) = 0.3: |t_sp| = 1 (T_max), tilted asin(0.3) = 0.304693 rad about +y.
  EXPECT_NEAR(out.thrust_N, max_thrust_N(), 1e-12);
  EXPECT_NEAR(out.q_sp_WB.angularDistance(about(qc::Vec3::UnitY(), std::asin(0.3))), 0.0, 1e-12);
  // The produced a_x = 0.3 g / th = 12.49 exceeds the 3 demanded: (P5) off, and e_v = 0.
  EXPECT_EQ(pc.velocity_integral_W_mps2().x(), 0.0);
}

// MPC_THR_MIN bounds the collective along z_B (PositionControl::_accelerationControl), not t_z: a
// tilted descent keeps its tilt at the thrust floor.
TEST(Px4Position, ThrustFloorActsOnTheCollectiveAndKeepsTheTilt) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.acc_ff_W_mps2 = qc::Vec3(5, 0, -9);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // tilt atan(5 / g) = 0.471214 rad; t = 0.81 th / g / cos = 0.0218 < 0.12, so t = 0.12 along z_B
  // (flooring t_z instead would give 0.1204 T_max at 0.082 rad).
  EXPECT_NEAR(out.thrust_N, 0.12 * max_thrust_N(), 1e-12);
  EXPECT_NEAR(out.q_sp_WB.angularDistance(about(qc::Vec3::UnitY(), std::atan(5.0 / kG))), 0.0, 1e-12);
}

TEST(Px4Position, VerticalAntiWindupAtMinimumThrust) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.pos_sp_W_m = qc::Vec3(0, 0, -100);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  // v_sp,z = -1.5 (MPC_Z_VEL_MAX_DN), a_z = -6, t = 3.81 / 9.81 th = 0.0915 < 0.12 = t_min with
  // e_v,z < 0: (P4) freezes the integral and the thrust is t_min T_max = 2.733471 N.
  EXPECT_EQ(pc.velocity_integral_W_mps2().z(), 0.0);
  EXPECT_NEAR(out.thrust_N, 0.12 * max_thrust_N(), 1e-12);
}

TEST(Px4Position, RejectsNonFiniteInputLeavingStateAndOutput) {
  qb::Px4PositionControl pc(qb::Px4PositionGains{}, kMass, max_thrust_N(), kG);
  qb::Px4PositionInput in;
  in.pos_sp_W_m = qc::Vec3(1, 0, 0);
  qb::Px4PositionOutput out;
  ASSERT_TRUE(pc.update(in, 0.02, out));
  const qc::Vec3 integral = pc.velocity_integral_W_mps2();
  const double thrust = out.thrust_N;
  for (double* field : {&in.pos_W_m.x(), &in.vel_W_mps.y(), &in.pos_sp_W_m.z(), &in.vel_ff_W_mps.x(), &in.acc_ff_W_mps2.y(),
                        &in.yaw_sp_rad, &in.yawspeed_ff_radps}) {
    const double saved = *field;
    *field = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(pc.update(in, 0.02, out));
    *field = saved;
  }
  EXPECT_FALSE(pc.update(in, 0.0, out));
  EXPECT_EQ(pc.velocity_integral_W_mps2(), integral);
  EXPECT_EQ(out.thrust_N, thrust);
}

// ---------------------------------------------------------------- PX4 attitude and rate control
TEST(Px4Attitude, TorqueScaleFromTheRotorCurves) {
  // L F(8000) = 0.2 * 5.69473 = 1.138946 N m; 2 M(8000) = 2 * 1.2e-6 * 8000^1.25 = 0.181582 N m.
  const qc::Vec3 s = qb::px4_torque_scale_Nm(qc::VehicleParams{}, kRotor);
  EXPECT_NEAR(s.x(), 1.1389462870847, 1e-12);
  EXPECT_NEAR(s.y(), s.x(), 0.0);
  EXPECT_NEAR(s.z(), 0.1815823889286, 1e-12);
}

TEST(Px4Attitude, RollStepMatchesHandValues) {
  const qc::Vec3 scale = qb::px4_torque_scale_Nm(qc::VehicleParams{}, kRotor);
  qb::Px4AttitudeControl ac(qb::Px4AttitudeGains{}, scale, 0.002);
  qb::Px4AttitudeInput in;
  in.q_sp_WB = about(qc::Vec3::UnitX(), 0.1);
  qb::Px4AttitudeOutput out;
  ASSERT_TRUE(ac.update(in, 0.002, out));
  // (A1)-(A3): q_red is the 0.1 rad roll itself, no yaw left; e_q = 2 sin(0.05) = 0.0999583,
  // Omega_sp,x = 6.5 e_q = 0.649729. (R1): tau = 0.15 * 0.649729 = 0.0974594 (no derivative
  // on the first step, no integral yet), 0.0974594 * 1.138946 N m.
  EXPECT_NEAR(out.rate_sp_B_radps.x(), 6.5 * 2.0 * std::sin(0.05), 1e-12);
  EXPECT_NEAR(out.rate_sp_B_radps.tail<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.torque_normalised.x(), 0.15 * 6.5 * 2.0 * std::sin(0.05), 1e-12);
  EXPECT_NEAR(out.torque_B_Nm.x(), out.torque_normalised.x() * scale.x(), 1e-15);
  // (R2): f = 1 - (0.649729 / 6.981317)^2 = 0.991338, i = 0.2 f 0.649729 * 0.002 = 2.576406e-4.
  const double e = 6.5 * 2.0 * std::sin(0.05);
  const double f = 1.0 - std::pow(e / (400.0 * std::numbers::pi / 180.0), 2);
  EXPECT_NEAR(ac.rate_integral().x(), 0.2 * f * e * 0.002, 1e-15);
  EXPECT_NEAR(ac.rate_integral().x(), 2.576406e-4, 1e-10);
}

TEST(Px4Attitude, YawWeightAndRateLimit) {
  qb::Px4AttitudeControl ac(qb::Px4AttitudeGains{}, qc::Vec3::Ones(), 0.002);
  // A pure 0.2 rad yaw error: q_red = 1, q_mix = (cos 0.1, 0, 0, sin 0.1), weighted to half angle
  // 0.4 * 0.1 = 0.04: e_q,z = 2 sin(0.04) = 0.0799787; K_z = 2.8 / 0.4 = 7: Omega_sp,z = 0.559851
  // (about MC_YAW_P times the error, 0.56: what setProportionalGain's compensation is for).
  const qc::Vec3 yaw = ac.rate_setpoint(Quat::Identity(), about(qc::Vec3::UnitZ(), 0.2), 0.0);
  EXPECT_NEAR(yaw.z(), 7.0 * 2.0 * std::sin(0.04), 1e-12);
  EXPECT_NEAR(yaw.head<2>().norm(), 0.0, 1e-12);
  // 1 rad roll: 6.5 * 2 sin(0.5) = 6.23 rad/s, limited to MC_ROLLRATE_MAX 220 deg/s = 3.839724.
  const qc::Vec3 roll = ac.rate_setpoint(Quat::Identity(), about(qc::Vec3::UnitX(), 1.0), 0.0);
  EXPECT_NEAR(roll.x(), 220.0 * std::numbers::pi / 180.0, 1e-12);
  // The yaw-rate feed-forward is about the world z axis, in body axes: level, it is body z.
  const qc::Vec3 ff = ac.rate_setpoint(Quat::Identity(), Quat::Identity(), 0.5);
  EXPECT_NEAR((ff - qc::Vec3(0, 0, 0.5)).norm(), 0.0, 1e-12);
}

TEST(Px4Attitude, SaturationStopsTheIntegralAndTheLimitHoldsIt) {
  qb::Px4AttitudeControl ac(qb::Px4AttitudeGains{}, qc::Vec3::Ones(), 0.002);
  qb::Px4AttitudeInput in;
  in.q_sp_WB = about(qc::Vec3::UnitX(), 0.1);
  in.saturated_positive[0] = true;
  qb::Px4AttitudeOutput out;
  ASSERT_TRUE(ac.update(in, 0.002, out));
  EXPECT_EQ(ac.rate_integral().x(), 0.0);  // positive error, positive saturation: clipped to 0
  in.saturated_positive[0] = false;
  for (int k = 0; k < 100000; ++k) ASSERT_TRUE(ac.update(in, 0.002, out));
  EXPECT_NEAR(ac.rate_integral().x(), 0.3, 1e-15);  // MC_RR_INT_LIM
}

TEST(Px4Attitude, RejectsNonFiniteInputLeavingState) {
  qb::Px4AttitudeControl ac(qb::Px4AttitudeGains{}, qc::Vec3::Ones(), 0.002);
  qb::Px4AttitudeInput in;
  in.q_sp_WB = about(qc::Vec3::UnitX(), 0.1);
  qb::Px4AttitudeOutput out;
  ASSERT_TRUE(ac.update(in, 0.002, out));
  const qc::Vec3 integral = ac.rate_integral();
  const qc::Vec3 torque = out.torque_B_Nm;
  in.gyro_B_radps.y() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ac.update(in, 0.002, out));
  in.gyro_B_radps.y() = 0.0;
  in.q_WB.x() = std::nan("");
  EXPECT_FALSE(ac.update(in, 0.002, out));
  in.q_WB = Quat::Identity();
  in.yawspeed_ff_radps = std::nan("");
  EXPECT_FALSE(ac.update(in, 0.002, out));
  EXPECT_EQ(ac.rate_integral(), integral);
  EXPECT_EQ(out.torque_B_Nm, torque);
}

// ---------------------------------------------------------------- Lee SE(3)
TEST(Se3, HoverIsExactlyMgWithNoTorque) {
  const qb::Se3Position pos(qb::Se3Gains{}, kMass, kG);
  const qb::Se3Attitude att(qb::Se3Gains{}, qc::VehicleParams{}.inertia_kgm2);
  qb::Se3PositionInput in;
  in.pos_W_m = in.pos_d_W_m = qc::Vec3(0, 0, 1);
  qb::Se3PositionOutput cmd;
  ASSERT_TRUE(pos.update(in, cmd));
  EXPECT_NEAR(cmd.thrust_N, kMass * kG, 1e-12);
  qb::Se3AttitudeInput ai;
  ai.q_d_WB = cmd.q_d_WB;
  ai.thrust_N = cmd.thrust_N;
  qb::Se3AttitudeOutput out;
  ASSERT_TRUE(att.update(ai, out));
  EXPECT_NEAR(out.thrust_N, kMass * kG, 1e-12);
  EXPECT_NEAR(out.torque_B_Nm.norm(), 0.0, 1e-15);
}

TEST(Se3, OneMetreStepAlongXMatchesHandValues) {
  const qb::Se3Position pos(qb::Se3Gains{}, kMass, kG);
  const qb::Se3Attitude att(qb::Se3Gains{}, qc::VehicleParams{}.inertia_kgm2);
  qb::Se3PositionInput in;
  in.pos_d_W_m = qc::Vec3(1, 0, 0);
  qb::Se3PositionOutput cmd;
  ASSERT_TRUE(pos.update(in, cmd));
  // (15): F_d / m = (6.5, 0, 9.81), |.| = 11.768012, F = 6.437102 N; (18)-(19) with psi = 0:
  // b2d = (0, 1, 0), R_d = R_y(theta), theta = atan2(6.5, 9.81) = 0.585034 rad.
  EXPECT_NEAR(cmd.thrust_N, 6.437102414511, 1e-9);
  EXPECT_NEAR(cmd.q_d_WB.angularDistance(about(qc::Vec3::UnitY(), std::atan2(6.5, 9.81))), 0.0, 1e-12);
  qb::Se3AttitudeInput ai;
  ai.q_d_WB = cmd.q_d_WB;
  ai.thrust_N = cmd.thrust_N;
  qb::Se3AttitudeOutput out;
  ASSERT_TRUE(att.update(ai, out));
  // (21): R = I, e_R = 1/2 (R_d^T - R_d)^vee = (0, -sin theta, 0); (16): M_y = Jy 544 sin theta =
  // 0.0033 * 544 * 6.5 / 11.768012 = 0.991569 N m; (17): f = F cos theta = m 9.81 = 5.366070 N.
  EXPECT_NEAR(out.e_R_B_rad.y(), -6.5 / 11.768011726711, 1e-12);
  EXPECT_NEAR(out.torque_B_Nm.y(), 0.991569372209, 1e-9);
  EXPECT_NEAR(out.torque_B_Nm.x(), 0.0, 1e-15);
  EXPECT_NEAR(out.thrust_N, kMass * kG, 1e-12);
}

TEST(Se3, GyroscopicTermAndRateDamping) {
  const qb::Se3Attitude att(qb::Se3Gains{}, qc::VehicleParams{}.inertia_kgm2);
  qb::Se3AttitudeInput ai;
  ai.gyro_B_radps = qc::Vec3(1, 0, 2);
  qb::Se3AttitudeOutput out;
  ASSERT_TRUE(att.update(ai, out));
  // J Omega = (0.0033, 0, 0.0116); Omega x J Omega = (0, 2 * 0.0033 - 0.0116, 0) = (0, -0.005, 0);
  // -J k_Omega Omega = (-0.0033 * 46.64, 0, -0.0058 * 2 * 46.64) = (-0.153912, 0, -0.541024).
  EXPECT_NEAR(out.torque_B_Nm.x(), -0.153912, 1e-12);
  EXPECT_NEAR(out.torque_B_Nm.y(), -0.005, 1e-12);
  EXPECT_NEAR(out.torque_B_Nm.z(), -0.541024, 1e-12);
}

TEST(Se3, FlatnessRatesMatchTheNumericalDerivativeOfTheDesiredAttitude) {
  // (20) against an independent derivation: on a perfectly tracked circle of radius 1 m at
  // 1.5 rad/s (x_d = (cos wt, sin wt, 1)), R_d(t) of (18)-(19) differentiated by central
  // differences gives Omega_d = (R_d^T R_d')^vee; the flatness formula must agree (and its
  // Omega_d' with the difference of Omega_d). Step h = 1e-4 s: truncation ~ h^2 |R'''| ~ 1e-8.
  const qb::Se3Position pos(qb::Se3Gains{}, kMass, kG);
  const double w = 1.5, yaw_rate = 0.3;
  auto command_at = [&](double t) {
    const qc::Reference ref = circle_at(t, w, yaw_rate);
    qb::Se3PositionInput in;
    in.pos_d_W_m = ref.pos_W_m;
    in.vel_d_W_mps = ref.vel_W_mps;
    in.acc_d_W_mps2 = ref.acc_W_mps2;
    in.jerk_d_W_mps3 = ref.jerk_W_mps3;
    in.snap_d_W_mps4 = ref.snap_W_mps4;
    in.yaw_d_rad = ref.yaw_rad;
    in.yaw_rate_d_radps = ref.yaw_rate_radps;
    in.pos_W_m = in.pos_d_W_m;
    in.vel_W_mps = in.vel_d_W_mps;
    qb::Se3PositionOutput out;
    EXPECT_TRUE(pos.update(in, out));
    return out;
  };
  const double t = 0.7, h = 1e-4;
  const auto now = command_at(t);
  const Eigen::Matrix3d r = now.q_d_WB.toRotationMatrix();
  const Eigen::Matrix3d r_dot =
      (command_at(t + h).q_d_WB.toRotationMatrix() - command_at(t - h).q_d_WB.toRotationMatrix()) / (2 * h);
  const Eigen::Matrix3d s = r.transpose() * r_dot;
  const qc::Vec3 omega_numeric(s(2, 1), s(0, 2), s(1, 0));
  EXPECT_NEAR((now.omega_d_Bd_radps - omega_numeric).norm(), 0.0, 1e-7) << omega_numeric.transpose();
  const qc::Vec3 alpha_numeric =
      (command_at(t + h).omega_d_Bd_radps - command_at(t - h).omega_d_Bd_radps) / (2 * h);
  EXPECT_NEAR((now.omega_dot_d_Bd_radps2 - alpha_numeric).norm(), 0.0, 1e-6) << alpha_numeric.transpose();
  // The case matters: the rates are not small.
  EXPECT_GT(now.omega_d_Bd_radps.norm(), 0.2);
  EXPECT_GT(now.omega_dot_d_Bd_radps2.norm(), 0.2);
}

TEST(Se3, RejectsNonFiniteInput) {
  const qb::Se3Position pos(qb::Se3Gains{}, kMass, kG);
  const qb::Se3Attitude att(qb::Se3Gains{}, qc::VehicleParams{}.inertia_kgm2);
  qb::Se3PositionInput in;
  qb::Se3PositionOutput cmd;
  cmd.thrust_N = 7.0;
  in.jerk_d_W_mps3.x() = std::nan("");
  EXPECT_FALSE(pos.update(in, cmd));
  in.jerk_d_W_mps3.x() = 0.0;
  in.pos_W_m.z() = kG / 15.0;  // F_d = m (0, 0, 9.81 - 15 * 0.654) = 0: no thrust direction
  EXPECT_FALSE(pos.update(in, cmd));
  EXPECT_EQ(cmd.thrust_N, 7.0);
  qb::Se3AttitudeInput ai;
  qb::Se3AttitudeOutput out;
  out.thrust_N = 3.0;
  ai.gyro_B_radps.z() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(att.update(ai, out));
  EXPECT_EQ(out.thrust_N, 3.0);
}

// ---------------------------------------------------------------- INDI
TEST(Indi, HoverAtHoverSpeedsCommandsTheSameSpeeds) {
  qb::IndiAttitude indi(qb::IndiGains{}, qc::VehicleParams{}, kRotor, 0.002);
  qb::IndiInput in;
  const double hover_rpm = kRotor.speed_for_thrust_rpm(kMass * kG / 4.0);  // 2784.7466 RPM
  in.rotor_speed_rpm.setConstant(hover_rpm);
  in.thrust_N = kMass * kG;
  qb::IndiOutput out;
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(indi.update(in, 0.002, out));
  // nu = 0, Omega'_f = 0, T_c = sum F(u_f): no increment.
  EXPECT_NEAR((out.rotor_speed_rpm - in.rotor_speed_rpm).norm(), 0.0, 1e-9);
}

TEST(Indi, RollErrorGivesTheHandDerivedSpeedIncrement) {
  qb::IndiAttitude indi(qb::IndiGains{}, qc::VehicleParams{}, kRotor, 0.002);
  qb::IndiInput in;
  const double hover_rpm = kRotor.speed_for_thrust_rpm(kMass * kG / 4.0);
  in.rotor_speed_rpm.setConstant(hover_rpm);
  in.thrust_N = kMass * kG;
  in.q_d_WB = about(qc::Vec3::UnitX(), 0.01);
  qb::IndiOutput out;
  ASSERT_TRUE(indi.update(in, 0.002, out));
  // (19): nu_x = 544 * 2 sin(0.005) = 5.439977 rad/s^2. Eq 34 slope at hover:
  // dF/dOmega = 1.37 * 2.56e-5 * 2784.75^0.37 = 6.59981e-4 N/RPM; roll row L/Jx (dF4 - dF2):
  // by symmetry dOmega4 = -dOmega2 = nu / (2 (0.2 / 0.0033) 6.59981e-4) = 68.0017 RPM, rotors 1, 3
  // unchanged (pitch, yaw and thrust rows need no increment to first order).
  EXPECT_NEAR(out.nu_B_radps2.x(), 544.0 * 2.0 * std::sin(0.005), 1e-12);
  EXPECT_NEAR(out.rotor_speed_rpm[3] - hover_rpm, 68.0017056, 1e-6);
  EXPECT_NEAR(out.rotor_speed_rpm[1] - hover_rpm, -68.0017056, 1e-6);
  EXPECT_NEAR(out.rotor_speed_rpm[0] - hover_rpm, 0.0, 1e-9);
  EXPECT_NEAR(out.rotor_speed_rpm[2] - hover_rpm, 0.0, 1e-9);
}

TEST(Indi, IncrementCancelsAMeasuredAngularAcceleration) {
  // A constant unmodelled moment makes the gyro ramp (Omega' = d) while the rotors are at hover:
  // after the filter's transient Omega'_f = d, and the increment asks the rotors for -d in the
  // roll row: dOmega4 = -d / (2 * 60.606 * 6.59981e-4). With d = 2 rad/s^2: -12.5006 RPM.
  qb::IndiAttitude indi(qb::IndiGains{}, qc::VehicleParams{}, kRotor, 0.002);
  qb::IndiInput in;
  const double hover_rpm = kRotor.speed_for_thrust_rpm(kMass * kG / 4.0);
  in.rotor_speed_rpm.setConstant(hover_rpm);
  in.thrust_N = kMass * kG;
  qb::IndiOutput out;
  const double d = 2.0;
  for (int k = 0; k < 500; ++k) {
    in.gyro_B_radps.x() = d * 0.002 * k;
    in.omega_ff_B_radps.x() = in.gyro_B_radps.x();  // rate damping off for this check
    ASSERT_TRUE(indi.update(in, 0.002, out));
  }
  EXPECT_NEAR(out.angular_accel_f_B_radps2.x(), d, 1e-9);
  const double expected = -d / (2.0 * (0.2 / 0.0033) * 6.599806959168e-4);
  EXPECT_NEAR(out.rotor_speed_rpm[3] - hover_rpm, expected, 1e-6);
  EXPECT_NEAR(out.rotor_speed_rpm[1] - hover_rpm, -expected, 1e-6);
}

TEST(Indi, RejectsNonFiniteInputLeavingState) {
  qb::IndiAttitude indi(qb::IndiGains{}, qc::VehicleParams{}, kRotor, 0.002);
  qb::IndiInput in;
  in.rotor_speed_rpm.setConstant(2784.0);
  in.thrust_N = kMass * kG;
  qb::IndiOutput out;
  ASSERT_TRUE(indi.update(in, 0.002, out));
  const qb::IndiAttitude before = indi;
  const qc::Vec4 speeds = out.rotor_speed_rpm;
  in.rotor_speed_rpm[2] = std::nan("");
  EXPECT_FALSE(indi.update(in, 0.002, out));
  in.rotor_speed_rpm[2] = 2784.0;
  in.thrust_N = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(indi.update(in, 0.002, out));
  in.thrust_N = kMass * kG;
  EXPECT_FALSE(indi.update(in, -0.002, out));
  EXPECT_EQ(out.rotor_speed_rpm, speeds);
  // Same state: the next valid step gives what a copy taken before the bad inputs gives.
  qb::IndiAttitude copy = before;
  qb::IndiOutput a, b;
  in.q_d_WB = about(qc::Vec3::UnitY(), 0.05);
  ASSERT_TRUE(indi.update(in, 0.002, a));
  ASSERT_TRUE(copy.update(in, 0.002, b));
  EXPECT_EQ(a.rotor_speed_rpm, b.rotor_speed_rpm);
}

TEST(BaselineGains, ValidationNamesTheLawAndTheField) {
  qb::Px4PositionGains pg;
  pg.vel_p_per_s.y() = -1.0;
  try {
    pg.validate();
    FAIL() << "negative gain accepted";
  } catch (const qc::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("pid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vel_p_per_s"), std::string::npos) << e.what();
  }
  // MPC_THR_XY_MARG at or above MPC_THR_MAX would leave no vertical thrust: refused, both named.
  qb::Px4PositionGains margin;
  margin.thrust_max = 0.25;
  margin.thrust_min = 0.1;
  EXPECT_EQ(quadfault::testing::thrown_message<qc::InvalidParameter>([&] { margin.validate(); }),
            "pid.thrust_max = 0.25: must be > thrust_xy_margin (0.3)");
  qb::Se3Gains sg;
  sg.kr_per_s2 = 0.0;
  EXPECT_THROW(sg.validate(), qc::InvalidParameter);
  qb::IndiGains ig;
  ig.filter_cutoff_hz = 300.0;  // above 250 Hz Nyquist of 500 Hz
  EXPECT_THROW(qb::IndiAttitude(ig, qc::VehicleParams{}, kRotor, 0.002), qc::InvalidParameter);
}

// ---------------------------------------------------------------- allocation and frames
#include "quadfault/core/torque_allocation.hpp"
#include "quadfault/core/attitude_kinematics.hpp"

namespace {
/// Eq 1 forward: thrust and torques of four rotor speeds through eq 34-35.
std::pair<double, qc::Vec3> forward_eq1(const qc::Vec4& w) {
  qc::Vec4 f, m;
  for (int i = 0; i < 4; ++i) f[i] = kRotor.thrust_N(w[i]), m[i] = kRotor.torque_Nm(w[i]);
  return {f.sum(), qc::Vec3(0.2 * (f[3] - f[1]), 0.2 * (f[2] - f[0]), m[0] - m[1] + m[2] - m[3])};
}
}  // namespace

TEST(TorqueAllocation, InvertsEq1AndEq34) {
  const qc::TorqueAllocation alloc(qc::VehicleParams{}, kRotor);
  // Hover: four times m g / 4 -> 2784.7466 RPM each, no torque.
  const qc::AllocationResult hover = alloc.allocate(kMass * kG, qc::Vec3::Zero());
  EXPECT_NEAR((hover.speed_rpm.array() - kRotor.speed_for_thrust_rpm(kMass * kG / 4)).abs().maxCoeff(), 0.0, 1e-9);
  // Roll and pitch torques are exact through the forward model; yaw to first order through
  // kappa = dM/dF at hover ((1.25 M) / (1.37 F) at 2784.7 RPM): 1 % tolerance for 0.01 N m.
  const qc::Vec3 tau(0.05, -0.03, 0.01);
  const auto [thrust, torque] = forward_eq1(alloc.allocate(kMass * kG, tau).speed_rpm);
  EXPECT_NEAR(thrust, kMass * kG, 1e-12);
  EXPECT_NEAR(torque.x(), 0.05, 1e-12);
  EXPECT_NEAR(torque.y(), -0.03, 1e-12);
  EXPECT_NEAR(torque.z(), 0.01, 0.01 * 0.01);
  EXPECT_FALSE(hover.saturated_positive.any() || hover.saturated_negative.any());
  // A roll torque of 2 N m stops rotor 2 (index 1) and saturates rotor 4: +roll is saturated.
  const qc::AllocationResult big = alloc.allocate(kMass * kG, qc::Vec3(2.0, 0, 0));
  EXPECT_TRUE(big.saturated_positive.x());
  EXPECT_FALSE(big.saturated_negative.x());
  EXPECT_EQ(big.speed_rpm[1], kRotor.min_speed_rpm);
}

TEST(VehicleFrames, EulerQuaternionRoundTripAndBodyRates) {
  const qc::Vec3 e(0.3, -0.2, 2.5);
  EXPECT_NEAR((qc::euler_from_quaternion(qc::quaternion_from_euler(e)) - e).norm(), 0.0, 1e-14);
  // R = Rz Ry Rx: a pure roll is a rotation about X.
  EXPECT_NEAR(qc::quaternion_from_euler(qc::Vec3(0.1, 0, 0)).angularDistance(about(qc::Vec3::UnitX(), 0.1)), 0.0, 1e-15);
  // A pure yaw rate 1 rad/s at roll 0.3, pitch -0.2: omega_B = (-sin(-0.2), sin 0.3 cos 0.2, cos 0.3 cos 0.2).
  const qc::Vec3 w = qc::body_rates_from_euler_rates(e, qc::Vec3(0, 0, 1));
  EXPECT_NEAR((w - qc::Vec3(std::sin(0.2), std::sin(0.3) * std::cos(0.2), std::cos(0.3) * std::cos(0.2))).norm(), 0.0, 1e-15);
}

// ---------------------------------------------------------------- feed-forward and telemetry through the interface
// (the step contract of every registered controller: controller_contract_test.cpp)
TEST(RegisteredBaselines, Se3SendsItsFlatnessRatesAndTracksThemOnBoard) {
  // The registered se3 on the perfectly tracked circle of Se3.FlatnessRates... (radius 1 m,
  // 1.5 rad/s, yaw rate 0.3 rad/s): the command carries Omega_d, which must be the rate of the
  // commanded attitude itself (central differences of R_d over h = 1e-4 s, as above: 1e-7), and
  // Omega_d'. On board, at the commanded attitude and rates (e_R = e_Omega = 0), eq 16 leaves
  // only the feed-forward: tau = J Omega_d' + Omega_d x J Omega_d, allocated by TorqueAllocation.
  const qc::VehicleParams v;
  const qc::ControllerPair se3 = qc::make_controller("se3", qc::default_gains("se3"), v);
  const double w = 1.5, yaw_rate = 0.3;
  auto command_at = [&](double t) {
    const qc::Reference ref = circle_at(t, w, yaw_rate);
    qc::PositionMeasurement m;
    m.pos_W_m = ref.pos_W_m;
    m.vel_W_mps = ref.vel_W_mps;
    qc::AttitudeCommand cmd;
    EXPECT_TRUE(se3.position->step(m, ref, 0.02, cmd));
    return cmd;
  };
  const double t = 0.7, h = 1e-4;
  const qc::AttitudeCommand now = command_at(t);
  const Eigen::Matrix3d r = now.attitude().toRotationMatrix();
  const Eigen::Matrix3d s = r.transpose() * (command_at(t + h).attitude().toRotationMatrix() -
                                             command_at(t - h).attitude().toRotationMatrix()) / (2 * h);
  EXPECT_NEAR((now.body_rate_ff_Bd_radps - qc::Vec3(s(2, 1), s(0, 2), s(1, 0))).norm(), 0.0, 1e-7);
  const qc::Vec3 alpha_numeric = (command_at(t + h).body_rate_ff_Bd_radps - command_at(t - h).body_rate_ff_Bd_radps) / (2 * h);
  EXPECT_NEAR((now.angular_accel_ff_Bd_radps2 - alpha_numeric).norm(), 0.0, 1e-6);
  EXPECT_GT(now.body_rate_ff_Bd_radps.norm(), 0.2);

  qc::AttitudeMeasurement at_command;
  at_command.q_WB = now.attitude();
  at_command.gyro_B_radps = now.body_rate_ff_Bd_radps;
  qc::RotorSpeedCommand rotors;
  ASSERT_TRUE(se3.attitude->step(at_command, now, 0.002, rotors));
  const qc::Vec3& om = now.body_rate_ff_Bd_radps;
  const qc::Vec3 tau = v.inertia_kgm2.cwiseProduct(now.angular_accel_ff_Bd_radps2) + om.cross(v.inertia_kgm2.cwiseProduct(om));
  const qc::Vec4 expected = qc::TorqueAllocation(v, kRotor).allocate(now.thrust_N, tau).speed_rpm;
  EXPECT_LT((rotors.speed_rpm - expected).cwiseAbs().maxCoeff(), 1e-9) << rotors.speed_rpm.transpose();
}

TEST(RegisteredBaselines, IndiIncrementsFromTheMeasuredRotorSpeeds) {
  // INDI's first step (filters start at the measurement): level, at rest, a level command of
  // U1 = m g. With telemetry at hover the demand is zero and the output is the telemetry itself;
  // with rotor 2 (index 1) reported 100 RPM slow the increment u_c - u_f solves G(u_f) du =
  // (0, 0, 0, m g - sum F(u_f)) (eq 11): it adds thrust but no torque to first order, so the
  // output differs from the telemetry and is not the hover speed either (the law reads the
  // telemetry, no model of its own); a non-finite telemetry is rejected.
  const qc::VehicleParams v;
  const double hover = kRotor.speed_for_thrust_rpm(0.25 * v.mass_kg * v.gravity_mps2);
  const qc::AttitudeCommand level = qc::AttitudeCommand::from_euler(qc::Vec3::Zero(), v.mass_kg * v.gravity_mps2);
  qc::AttitudeMeasurement m;
  m.rotor_speed_rpm = qc::Vec4::Constant(hover);
  qc::RotorSpeedCommand out;
  {
    const qc::ControllerPair indi = qc::make_controller("indi", qc::default_gains("indi"), v);
    ASSERT_TRUE(indi.attitude->step(m, level, 0.002, out));
    EXPECT_LT((out.speed_rpm - m.rotor_speed_rpm).cwiseAbs().maxCoeff(), 1e-6);  // the filter's DC gain, rounded
  }
  m.rotor_speed_rpm[1] = hover - 100.0;
  const qc::ControllerPair indi = qc::make_controller("indi", qc::default_gains("indi"), v);
  ASSERT_TRUE(indi.attitude->step(m, level, 0.002, out));
  // G written out from eq 1 and the slopes of eq 34-35 (F' = 1.37 kF w^0.37, M' = 1.25 kM w^0.25,
  // kF = 2.56e-5, kM = 1.2e-6), L = 0.2 m, J = (0.0033, 0.0033, 0.0058) kg m^2: rows roll (F4 - F2) L / Jx,
  // pitch (F3 - F1) L / Jy, yaw (M1 - M2 + M3 - M4) / Jz, thrust sum F.
  Eigen::Matrix4d g;
  qc::Vec4 df, dm;
  double thrust_f = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double w = m.rotor_speed_rpm[i];
    df[i] = 1.37 * 2.56e-5 * std::pow(w, 0.37);
    dm[i] = 1.25 * 1.2e-6 * std::pow(w, 0.25);
    thrust_f += 2.56e-5 * std::pow(w, 1.37);
  }
  const double lx = 0.2 / 0.0033, ly = 0.2 / 0.0033, iz = 1.0 / 0.0058;
  g << 0.0, -lx * df[1], 0.0, lx * df[3],
      -ly * df[0], 0.0, ly * df[2], 0.0,
      iz * dm[0], -iz * dm[1], iz * dm[2], -iz * dm[3],
      df[0], df[1], df[2], df[3];
  const qc::Vec4 du = g.inverse() * qc::Vec4(0.0, 0.0, 0.0, v.mass_kg * v.gravity_mps2 - thrust_f);
  EXPECT_LT((out.speed_rpm - (m.rotor_speed_rpm + du)).cwiseAbs().maxCoeff(), 1e-6) << out.speed_rpm.transpose();
  EXPECT_GT((out.speed_rpm - qc::Vec4::Constant(hover)).cwiseAbs().maxCoeff(), 1.0);
  // Through eq 1 forward (forward_eq1): the output meets m g but for Taylor's second-order term
  // sum F''(u_f) du^2 / 2, F'' = 0.37 1.37 kF w^-0.63, 1.095e-4 N here (du = 24.8-25.1 RPM; the
  // deficit is 0.0656 N); measured 1.093e-4 N, 2e-7 N off (the third order): tolerance 1e-6 N. Its
  // torques are the telemetry's (that of rotor 2 being slow) to second order: measured 2.8e-7 N m
  // apart, tolerance 1e-6 N m, where 1 RPM more on rotor 4 alone is 1.3e-4 N m.
  const auto [thrust_N, torque_Nm] = forward_eq1(out.speed_rpm);
  double second_order_N = 0.0;
  for (int i = 0; i < 4; ++i)
    second_order_N += 0.5 * 0.37 * 1.37 * 2.56e-5 * std::pow(m.rotor_speed_rpm[i], -0.63) * du[i] * du[i];
  EXPECT_NEAR(thrust_N - v.mass_kg * v.gravity_mps2, second_order_N, 1e-6);
  EXPECT_LT((torque_Nm - forward_eq1(m.rotor_speed_rpm).second).norm(), 1e-6);
  const qc::RotorSpeedCommand kept = out;
  m.rotor_speed_rpm[2] = std::nan("");
  EXPECT_FALSE(indi.attitude->step(m, level, 0.002, out));
  EXPECT_EQ(out.speed_rpm, kept.speed_rpm);
}

TEST(RegisteredBaselines, PidSendsTheYawRateAndAddsItAboutWorldZOnBoard) {
  // PX4's yaw-rate feed-forward through the interface: the registered pid's position part sends
  // psi_d' = 0.5 rad/s as the body-rate feed-forward R_d^T e_z psi_d' (0.5 m off in x, so R_d is
  // tilted and the vector is not body z). On board, at the commanded attitude with zero rates,
  // (A3) leaves Omega_sp = R^T e_z psi_d' (e_q = 0, within the rate limits) and (R1)'s first step
  // tau = K_P Omega_sp (no derivative yet, no integral), allocated in N m through the torque scale.
  const qc::VehicleParams v;
  const qc::ControllerPair pid = qc::make_controller("pid", qc::default_gains("pid"), v);
  qc::Reference ref;
  ref.pos_W_m = qc::Vec3(0.0, 0.0, 1.0);
  ref.yaw_rad = 0.3;
  ref.yaw_rate_radps = 0.5;
  qc::PositionMeasurement m;
  m.pos_W_m = qc::Vec3(0.5, 0.0, 1.0);
  qc::AttitudeCommand cmd;
  ASSERT_TRUE(pid.position->step(m, ref, 0.02, cmd));
  const qc::Vec3 expected_ff = cmd.attitude().conjugate() * qc::Vec3(0.0, 0.0, 0.5);
  EXPECT_LT((cmd.body_rate_ff_Bd_radps - expected_ff).norm(), 1e-15);
  EXPECT_GT(expected_ff.head<2>().norm(), 0.01);  // tilted: not only body z

  qc::AttitudeMeasurement at_command;
  at_command.q_WB = cmd.attitude();
  qc::RotorSpeedCommand rotors;
  ASSERT_TRUE(pid.attitude->step(at_command, cmd, 0.002, rotors));
  const qb::Px4AttitudeGains g;
  const qc::Vec3 tau = qb::px4_torque_scale_Nm(v, kRotor).cwiseProduct(g.rate_p.cwiseProduct(expected_ff));
  const qc::Vec4 expected = qc::TorqueAllocation(v, kRotor).allocate(cmd.thrust_N, tau).speed_rpm;
  EXPECT_LT((rotors.speed_rpm - expected).cwiseAbs().maxCoeff(), 1e-9) << rotors.speed_rpm.transpose();
}
