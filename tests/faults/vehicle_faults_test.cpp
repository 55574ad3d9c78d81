// Payload, rotor damage and the drag board, checked on the VehicleCondition they produce (the plant's
// use of the condition is tested in tests/plant and, closed loop, in faults_flight_test).
#include <gtest/gtest.h>

#include "fault_probe.hpp"
#include "quadfault/core/rotor_curve.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/drag_board.hpp"
#include "quadfault/faults/payload_step.hpp"
#include "quadfault/faults/rotor_damage.hpp"

namespace quadfault::faults {
namespace {

using testing::condition_at;

TEST(PayloadStep, AttachesItsMassAndOffsetWhileScheduled) {
  PayloadStep payload({Schedule{3.0, 8.0}, 0.2, core::Vec3(0.01, 0.0, -0.03)});
  EXPECT_EQ(condition_at(payload, 2.0).attached_count, 0);
  const plant::VehicleCondition on = condition_at(payload, 3.0);
  ASSERT_EQ(on.attached_count, 1);
  EXPECT_EQ(on.attached[0].mass_kg, 0.2);
  EXPECT_EQ(on.attached[0].offset_B_m, core::Vec3(0.01, 0.0, -0.03));
  EXPECT_EQ(condition_at(payload, 8.0).attached_count, 0);
}

TEST(PayloadStep, RejectsImpossibleMassAndOffset) {
  EXPECT_THROW(PayloadStep({Schedule{}, -0.1, core::Vec3::Zero()}), InvalidParameter);
  EXPECT_THROW(PayloadStep({Schedule{}, 0.0, core::Vec3::Zero()}), InvalidParameter);
  EXPECT_THROW(PayloadStep({Schedule{}, 0.2, core::Vec3(2.0, 0.0, 0.0)}), InvalidParameter);
  EXPECT_THROW(PayloadStep({Schedule{}, std::nan(""), core::Vec3::Zero()}), InvalidParameter);
}

/// U1 and U4 of eq 1 from the rotor speeds and the condition's efficiencies (eq 34-35):
/// U1 = sum eff_i F(Omega_i), U4 = eff_1 M_1 - eff_2 M_2 + eff_3 M_3 - eff_4 M_4.
struct Inputs {
  double u1_N, u4_Nm;
};
Inputs inputs(const plant::VehicleCondition& c, double speed_rpm) {
  const core::RotorCurve curve;
  Inputs u{0.0, 0.0};
  for (std::size_t i = 0; i < 4; ++i) {
    u.u1_N += c.rotor_efficiency[i] * curve.thrust_N(speed_rpm);
    u.u4_Nm += (i % 2 == 0 ? 1.0 : -1.0) * c.rotor_efficiency[i] * curve.torque_Nm(speed_rpm);
  }
  return u;
}

TEST(RotorDamage, OneRotorCutGivesExpectedThrustAndYawTorqueImbalance) {
  // At the hover speed 2790 RPM: F = 2.56e-5 * 2790^1.37 = 1.344986 N, M = 1.20e-6 * 2790^1.25 =
  // 0.0243325 N m (computed by hand with Python). Rotor 0 (eq 1's rotor 1) losing 20 %:
  // U1 = 3.8 F = 5.110946 N instead of 4 F, and U4 = 0.8 M - M + M - M = -0.2 M = -0.0048665 N m.
  RotorDamage damage({Schedule{3.0, std::nullopt}, 0, 0.2, 0.0});
  const Inputs u = inputs(condition_at(damage, 3.0), 2790.0);
  EXPECT_NEAR(u.u1_N, 5.110946, 1e-5);
  EXPECT_NEAR(u.u4_Nm, -0.0048665, 1e-7);
  const Inputs nominal = inputs(plant::VehicleCondition{}, 2790.0);
  EXPECT_NEAR(nominal.u4_Nm, 0.0, 1e-15);
}

TEST(RotorDamage, CollectiveLossScalesAllRotorsAndKeepsYawBalanced) {
  // The paper's Fig 7b: 5 % of the collective thrust: U1 = 0.95 * 4 F, U4 = 0.
  RotorDamage damage({Schedule{3.0, std::nullopt}, std::nullopt, 0.05, 0.0});
  const plant::VehicleCondition c = condition_at(damage, 3.0);
  for (double eff : c.rotor_efficiency) EXPECT_DOUBLE_EQ(eff, 0.95);
  const Inputs u = inputs(c, 2790.0);
  EXPECT_NEAR(u.u1_N, 0.95 * 4.0 * 1.344986, 1e-5);
  EXPECT_NEAR(u.u4_Nm, 0.0, 1e-15);
}

TEST(RotorDamage, TwoDamagesOnOneRotorCompoundAndImbalanceAdds) {
  // Efficiencies multiply: (1 - 0.2)(1 - 0.5) = 0.4; imbalance amplitudes add: 0.3 + 0.2 N.
  RotorDamage cut({Schedule{0.0, std::nullopt}, 2, 0.2, 0.3});
  RotorDamage more({Schedule{0.0, std::nullopt}, 2, 0.5, 0.2});
  std::mt19937_64 rng(1);
  plant::VehicleCondition c;
  cut.apply({}, rng, c);
  more.apply({}, rng, c);
  EXPECT_DOUBLE_EQ(c.rotor_efficiency[2], 0.4);
  EXPECT_DOUBLE_EQ(c.rotor_imbalance_N[2], 0.5);
  EXPECT_EQ(c.rotor_efficiency[0], 1.0);
  EXPECT_EQ(c.rotor_imbalance_N[1], 0.0);
}

TEST(RotorDamage, RejectsRotorFourAndTotalLoss) {
  EXPECT_THROW(RotorDamage({Schedule{}, 4, 0.2, 0.0}), InvalidParameter);
  EXPECT_THROW(RotorDamage({Schedule{}, -1, 0.2, 0.0}), InvalidParameter);
  EXPECT_THROW(RotorDamage({Schedule{}, 0, 1.0, 0.0}), InvalidParameter);
  EXPECT_THROW(RotorDamage({Schedule{}, 0, 0.2, -1.0}), InvalidParameter);
}

TEST(DragBoard, MultipliesDragWhileScheduled) {
  DragBoard board({Schedule{1.0, std::nullopt}, 2.0});
  EXPECT_EQ(condition_at(board, 0.999).drag_multiplier, 1.0);
  EXPECT_EQ(condition_at(board, 1.0).drag_multiplier, 2.0);
}

}  // namespace
}  // namespace quadfault::faults
