// The position step's finiteness test (backstepping_position.cpp: one every_finite() test on the
// law's outputs, which every input reaches, before any state changes) rejects a non-finite value
// in any input field and leaves the command and the state unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadfault/core/backstepping_position.hpp"

namespace qc = quadfault::core;

namespace {

/// A step from the hover at 1 m that changes the observer and the integral, for comparing states.
bool probe_step(qc::BacksteppingPositionController& ctl, qc::AttitudeCommand& cmd) {
  qc::PositionMeasurement m;
  m.pos_W_m = qc::Vec3(0.1, -0.2, 0.9);
  m.vel_W_mps = qc::Vec3(0.3, 0.1, -0.2);
  qc::Reference r;
  r.pos_W_m = qc::Vec3(0.0, 0.0, 1.0);
  return ctl.step(m, r, 0.02, cmd);
}

}  // namespace

TEST(BacksteppingFiniteInputs, RejectsEachNonFiniteFieldAndLeavesTheStateAsItWas) {
  const qc::BacksteppingPositionController fresh("dob", qc::VehicleParams{}, qc::BacksteppingParams{});
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  // 22 scalar inputs: 7 vectors of 3 (the measured position, velocity and attitude; the reference's
  // position, velocity, acceleration and position_loop), the reference yaw; dt_s is checked below.
  constexpr int kFields = 22;
  for (int field = 0; field < kFields; ++field)
    for (const double value : bad) {
      qc::BacksteppingPositionController ctl = fresh;
      qc::AttitudeCommand cmd = qc::AttitudeCommand::from_euler(qc::Vec3(1.0, 2.0, 3.0), 4.0);
      ASSERT_TRUE(probe_step(ctl, cmd));  // an observer estimate and an integral to keep
      qc::BacksteppingPositionController before = ctl;
      qc::PositionMeasurement m;
      qc::Reference r;
      double* slots[kFields];
      for (int i = 0; i < 3; ++i) {
        slots[i] = &m.pos_W_m[i];
        slots[3 + i] = &m.vel_W_mps[i];
        slots[6 + i] = &m.euler_rad[i];
        slots[9 + i] = &r.pos_W_m[i];
        slots[12 + i] = &r.vel_W_mps[i];
        slots[15 + i] = &r.acc_W_mps2[i];
        slots[18 + i] = &r.position_loop[i];
      }
      slots[21] = &r.yaw_rad;
      *slots[field] = value;
      const qc::AttitudeCommand kept = cmd;
      EXPECT_FALSE(ctl.step(m, r, 0.02, cmd)) << "field " << field << " = " << value;
      EXPECT_EQ(cmd.thrust_N, kept.thrust_N);
      EXPECT_EQ(cmd.euler_rad(), kept.euler_rad());
      // The state is untouched: the estimate, and the next step (observer prediction, integral).
      EXPECT_EQ(ctl.disturbance_estimate_W_mps2(), before.disturbance_estimate_W_mps2());
      qc::AttitudeCommand next, next_before;
      ASSERT_TRUE(probe_step(ctl, next));
      ASSERT_TRUE(probe_step(before, next_before));
      EXPECT_EQ(next.thrust_N, next_before.thrust_N) << "field " << field;
      EXPECT_EQ(next.euler_rad(), next_before.euler_rad()) << "field " << field;
    }
  qc::BacksteppingPositionController ctl = fresh;
  qc::PositionMeasurement m;
  qc::Reference r;
  ctl.reset(m);
  qc::AttitudeCommand cmd;
  EXPECT_FALSE(ctl.step(m, r, std::numeric_limits<double>::infinity(), cmd));
  EXPECT_FALSE(ctl.step(m, r, 0.0, cmd));
  // Finite values whose difference is 0 are finite inputs with a finite law: z1 = 0.
  m.pos_W_m = qc::Vec3::Constant(1e308);
  r.pos_W_m = qc::Vec3::Constant(1e308);
  EXPECT_TRUE(ctl.step(m, r, 0.02, cmd));
  // A finite input that makes the law overflow is rejected too, and nothing changes: the drag of
  // eq 10 at 1e200 m/s is k v|v| = 1e400 N, infinite in double.
  m = qc::PositionMeasurement{};
  r = qc::Reference{};
  m.vel_W_mps.x() = 1e200;
  qc::AttitudeCommand kept = qc::AttitudeCommand::from_euler(qc::Vec3(1.0, 2.0, 3.0), 4.0);
  cmd = kept;
  EXPECT_FALSE(ctl.step(m, r, 0.02, cmd));
  EXPECT_EQ(cmd.thrust_N, kept.thrust_N);
}
