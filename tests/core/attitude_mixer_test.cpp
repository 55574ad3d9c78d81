// Attitude backstepping (eq 23-24) and the mixer (eq 25, 37) against eq 1's allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "quadfault/core/attitude_backstepping.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace qc = quadfault::core;

namespace {
/// Eq 1 with the rotor curves of eq 34-35, written from the paper independently of the mixer:
/// U1 = sum F, U2 = (F4 - F2) L, U3 = (F3 - F1) L, U4 = M1 - M2 + M3 - M4.
qc::Vec4 allocation(const qc::Vec4& speed_rpm, double arm_m) {
  qc::Vec4 f, m;
  for (int i = 0; i < 4; ++i) {
    f[i] = 2.56e-5 * std::pow(speed_rpm[i], 1.37);
    m[i] = 1.20e-6 * std::pow(speed_rpm[i], 1.25);
  }
  return {f.sum(), (f[3] - f[1]) * arm_m, (f[2] - f[0]) * arm_m, m[0] - m[1] + m[2] - m[3]};
}
}  // namespace

TEST(AttitudeBackstepping, MatchesEq23And24AndMixer) {
  // q = (0.1, -0.05, 0.2), q' = (0.5, 0, -0.1), q_d = (0, 0, 0.1), ka = 10, kr = 12:
  // z_a1 = (0.1, -0.05, 0.1); alpha_a1 = (-1, 0.5, -1); z_a2 = (1.5, -0.5, 0.9);
  // u_a = -12 z_a2 = (-18, 6, -10.8). Thrust 4 F(2800 RPM) gives kT U1 = 2800 RPM, so with
  // k = 40 RPM: roll = -720, pitch = 240, yaw = -432 RPM and eq 25 (signs of eq 1):
  // Omega = (2800 - 240 - 432, 2800 + 720 + 432, 2800 + 240 - 432, 2800 - 720 + 432)
  //       = (2128, 3952, 2608, 2512) RPM.
  qc::AttitudeBacksteppingController ctl{qc::AttitudeParams{}};
  qc::AttitudeMeasurement m;
  m.euler_rad = qc::Vec3(0.1, -0.05, 0.2);
  m.euler_rate_radps = qc::Vec3(0.5, 0.0, -0.1);
  const qc::AttitudeCommand cmd = qc::AttitudeCommand::from_euler(qc::Vec3(0.0, 0.0, 0.1), 4.0 * 2.56e-5 * std::pow(2800.0, 1.37));
  EXPECT_NEAR((ctl.torque_inputs(m, cmd) - qc::Vec3(-18, 6, -10.8)).norm(), 0.0, 1e-12);
  qc::RotorSpeedCommand out;
  ASSERT_TRUE(ctl.step(m, cmd, 0.002, out));
  EXPECT_NEAR((out.speed_rpm - qc::Vec4(2128, 3952, 2608, 2512)).norm(), 0.0, 1e-9);
}

TEST(AttitudeBackstepping, YawErrorTurnsTheShortWay) {
  // psi = 3.1, psi_d = -3.1: the raw error 6.2 rad wraps to 6.2 - 2 pi = -0.0832 rad, so
  // the vehicle turns 0.083 rad forward instead of 6.2 rad back.
  qc::AttitudeBacksteppingController ctl{qc::AttitudeParams{}};
  qc::AttitudeMeasurement m;
  m.euler_rad.z() = 3.1;
  const qc::AttitudeCommand cmd = qc::AttitudeCommand::from_euler(qc::Vec3(0.0, 0.0, -3.1), 5.0);
  // u_a = -kr (q' + ka z_a1) = -120 (6.2 - 2 pi) = +9.98: a positive yaw input, towards psi_d.
  EXPECT_NEAR(ctl.torque_inputs(m, cmd).z(), -12.0 * 10.0 * (6.2 - 2.0 * M_PI), 1e-9);
}

TEST(AttitudeBackstepping, RejectsEachNonFiniteInputLeavingTheOutput) {
  // Ten scalar inputs: the measured Euler angles and rates, the commanded angles and thrust; each
  // NaN or infinite in turn makes the step return false with out as it was.
  qc::AttitudeBacksteppingController ctl{qc::AttitudeParams{}};
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (int field = 0; field < 10; ++field)
    for (const double value : bad) {
      qc::AttitudeMeasurement m;
      qc::Vec3 euler_des_rad = qc::Vec3::Zero();
      double thrust_N = 5.0;
      double* slots[10];
      for (int i = 0; i < 3; ++i) {
        slots[i] = &m.euler_rad[i];
        slots[3 + i] = &m.euler_rate_radps[i];
        slots[6 + i] = &euler_des_rad[i];
      }
      slots[9] = &thrust_N;
      *slots[field] = value;
      qc::RotorSpeedCommand out;
      out.speed_rpm.setConstant(7.0);
      EXPECT_FALSE(ctl.step(m, qc::AttitudeCommand::from_euler(euler_des_rad, thrust_N), 0.002, out))
          << "field " << field << " = " << value;
      EXPECT_EQ(out.speed_rpm, qc::Vec4::Constant(7.0));
    }
  qc::RotorSpeedCommand out;
  EXPECT_TRUE(ctl.step(qc::AttitudeMeasurement{}, qc::AttitudeCommand::from_euler(qc::Vec3::Zero(), 5.0), 0.002, out));
  EXPECT_FALSE(ctl.step(qc::AttitudeMeasurement{}, qc::AttitudeCommand::from_euler(qc::Vec3::Zero(), 5.0), 0.0, out));
}

TEST(Mixer, UnmixInvertsMixInTheUnclampedRange) {
  // Seeded sweep of scaled inputs that keep every speed inside (1, 8000) RPM:
  // kT U1 in [2000, 6000] RPM and every torque term within +-400 RPM.
  const qc::Mixer mixer{qc::MixerParams{}};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> thrust(0.5, 1.5), torque(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    qc::ScaledInputs u;
    u.thrust = thrust(rng);
    u.torque = qc::Vec3(torque(rng), torque(rng), torque(rng));
    const qc::ScaledInputs back = mixer.unmix(mixer.mix_rpm(u));
    ASSERT_NEAR(back.thrust, u.thrust, 1e-12);
    ASSERT_NEAR((back.torque - u.torque).norm(), 0.0, 1e-10);
  }
}

TEST(Mixer, ClampsToTheRotorSpeedLimits) {
  const qc::Mixer mixer{qc::MixerParams{}};
  qc::ScaledInputs u;
  u.thrust = 3.0;  // 12000 RPM requested
  u.torque = qc::Vec3(100.0, -100.0, 100.0);
  const qc::Vec4 s = mixer.mix_rpm(u);
  EXPECT_EQ(s.maxCoeff(), 8000.0);
  u.thrust = -1.0;
  u.torque.setZero();
  EXPECT_EQ(mixer.mix_rpm(u), qc::Vec4::Constant(1.0));
  EXPECT_NEAR(mixer.scaled_thrust(0.0), 0.0, 1e-12);
}

TEST(Mixer, ScaledInputsHaveTheSignsOfEq1) {
  // From hover speed, a positive scaled U2 (U3, U4) must raise the eq 1 roll (pitch, yaw) torque
  // and leave the other two unchanged to first order (the curvature of eq 34-35 leaves a
  // second-order residue: measured 1.6e-6 against a primary change of 1e-2, so the tolerance is
  // 1e-3 of the primary change).
  const qc::Mixer mixer{qc::MixerParams{}};
  const qc::VehicleParams v;
  qc::ScaledInputs hover;
  hover.thrust = mixer.scaled_thrust(v.mass_kg * v.gravity_mps2);
  // kT U1 = (m g / 4 / kF)^(1/1.37) = (1.34152 / 2.56e-5)^(0.729927) = 52403^0.729927
  //       = e^(10.8668 * 0.729927) = 2784.7 RPM (model.md: "about 2790").
  EXPECT_NEAR(4000.0 * hover.thrust, 2784.7, 0.1);
  const qc::Vec4 base = allocation(mixer.mix_rpm(hover), v.arm_m);
  EXPECT_NEAR(base[0], v.mass_kg * v.gravity_mps2, 1e-9);
  for (int axis = 0; axis < 3; ++axis) {
    qc::ScaledInputs u = hover;
    u.torque[axis] = 1.0;
    const qc::Vec4 d = allocation(mixer.mix_rpm(u), v.arm_m) - base;
    EXPECT_GT(d[axis + 1], 0.0) << "axis " << axis;
    for (int other = 0; other < 3; ++other)
      if (other != axis) {
        EXPECT_NEAR(d[other + 1], 0.0, 1e-3 * d[axis + 1]) << "axis " << axis << " other " << other;
      }
  }
}
