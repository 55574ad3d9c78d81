// ReferencePlant (RK4, exact rotor lag) against values derived by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_helpers.hpp"
#include "quadfault/plant/reference_plant.hpp"

namespace quadfault::plant {
namespace {

using namespace testing;  // plant_test_helpers.hpp

TEST(ReferencePlant, HoverTrimHoldsPositionForTenSeconds) {
  const PlantState s = hold_trim<ReferencePlant>(free_air(), 10000);
  const double drift_m = (s.pos_W_m - core::Vec3(0.0, 0.0, 1.0)).norm();
  EXPECT_LT(drift_m, 1e-9) << "drift " << drift_m;  // measured ~1e-13 m
}

TEST(ReferencePlant, FreeFallIsExactForConstantAcceleration) {
  // RK4 integrates a constant acceleration exactly: z(1 s) = 100 - g / 2 (tolerance 1e-9 m).
  const PlantConfig config = free_air();
  const PlantState s = drop<ReferencePlant>(config, 100.0, 0.0, 1000);
  EXPECT_NEAR(s.pos_W_m.z(), 100.0 - 0.5 * config.vehicle.gravity_mps2, 1e-9);
}

TEST(ReferencePlant, FallWithDragMatchesTanhSolution) {
  // v(t) = -v_t tanh(g t / v_t), v_t = sqrt(m g / k) = 17.77 m/s; RK4 at 1 kHz: tolerance 1e-8 m/s.
  const PlantConfig config = free_air();
  const PlantState s = drop<ReferencePlant>(config, 500.0, 1.0, 3000);
  const double g = config.vehicle.gravity_mps2;
  const double v_t = std::sqrt(config.vehicle.mass_kg * g / config.vehicle.drag_coeff_kgpm.z());
  EXPECT_NEAR(s.vel_W_mps.z(), -v_t * std::tanh(g * 3.0 / v_t), 1e-8);
}

TEST(ReferencePlant, RotorLagStepResponse) {
  // Omega(t) = 3200 - 800 e^(-t/tau). The plant solves eq 2 exactly (a factor e^(-dt/tau) per
  // step), so only rounding remains: 51 products of about 1e-16 relative error on 800 RPM, ~1e-11
  // RPM. Tolerance 1e-9 RPM.
  const PlantConfig config = free_air();
  ReferencePlant plant(config, spinning_at(core::Vec4::Constant(2400.0)));
  run_for(plant, core::Vec4::Constant(3200.0), VehicleCondition{}, 51);
  const double expected = 3200.0 - 800.0 * std::exp(-0.051 / config.rotor_time_constant_s);
  EXPECT_NEAR(plant.state().rotor_speed_rpm[2], expected, 1e-9);
}

TEST(ReferencePlant, YawTorqueSignFollowsEqOne) {
  // Rotors 1 and 3 faster: U4 = M1 - M2 + M3 - M4 > 0, so the heading rate grows positive.
  const PlantConfig config = free_air();
  const core::Vec4 speed(2900.0, 2700.0, 2900.0, 2700.0);
  ReferencePlant plant(config, spinning_at(speed));
  plant.step(speed);
  const core::RotorCurve& c = config.rotor;
  const double U4 = 2.0 * (c.torque_Nm(2900.0) - c.torque_Nm(2700.0));
  EXPECT_NEAR(plant.state().omega_B_radps.z() / config.dt_s, U4 / config.vehicle.inertia_kgm2.z(),
              1e-9 * U4 / config.vehicle.inertia_kgm2.z());
  EXPECT_NEAR(plant.state().omega_B_radps.head<2>().norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace quadfault::plant
