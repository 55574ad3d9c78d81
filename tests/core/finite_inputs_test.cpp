// The position step's input check (one sum of x - x over every input, backstepping_position.cpp)
// rejects a non-finite value in any field and leaves the command and the state unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadfault/core/backstepping_position.hpp"

namespace qc = quadfault::core;

TEST(BacksteppingFiniteInputs, RejectsEachNonFiniteFieldAndAcceptsLargeFiniteOnes) {
  const qc::BacksteppingPositionController fresh("dob", qc::VehicleParams{}, qc::BacksteppingParams{});
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  // 19 scalar inputs: 6 vectors of 3, the reference yaw; dt_s is checked below.
  for (int field = 0; field < 19; ++field)
    for (const double value : bad) {
      qc::BacksteppingPositionController ctl = fresh;
      qc::PositionMeasurement m;
      qc::Reference r;
      ctl.reset(m);
      double* slots[19];
      for (int i = 0; i < 3; ++i) {
        slots[i] = &m.pos_W_m[i];
        slots[3 + i] = &m.vel_W_mps[i];
        slots[6 + i] = &m.euler_rad[i];
        slots[9 + i] = &r.pos_W_m[i];
        slots[12 + i] = &r.vel_W_mps[i];
        slots[15 + i] = &r.acc_W_mps2[i];
      }
      slots[18] = &r.yaw_rad;
      *slots[field] = value;
      qc::AttitudeCommand cmd = qc::AttitudeCommand::from_euler(qc::Vec3(1.0, 2.0, 3.0), 4.0);
      EXPECT_FALSE(ctl.step(m, r, 0.02, cmd)) << "field " << field << " = " << value;
      EXPECT_EQ(cmd.thrust_N, 4.0);
      EXPECT_EQ(ctl.disturbance_estimate_W_mps2(), qc::Vec3::Zero());
    }
  qc::BacksteppingPositionController ctl = fresh;
  qc::PositionMeasurement m;
  qc::Reference r;
  ctl.reset(m);
  qc::AttitudeCommand cmd;
  EXPECT_FALSE(ctl.step(m, r, std::numeric_limits<double>::infinity(), cmd));
  EXPECT_FALSE(ctl.step(m, r, 0.0, cmd));
  // Finite values whose sum would overflow are still finite inputs: x - x stays 0 for each.
  m.pos_W_m = qc::Vec3::Constant(1e308);
  r.pos_W_m = qc::Vec3::Constant(1e308);
  EXPECT_TRUE(ctl.step(m, r, 0.02, cmd));
}
