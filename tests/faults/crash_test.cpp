// Crash detection (plant::CrashLimits) in closed-loop flights of both plants: a vehicle whose four
// rotors stop falls to the ground and the flight ends `crashed` with the impact speed of a fall
// from its height; a gentle touch is no crash; a flip without a ground stays a divergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "../plant/fake_controllers.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/faults/rotor_off.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/plant_state.hpp"

namespace quadfault::faults {
namespace {

plant::FlightModel hover_at(double z_m, plant::PlantKind kind) {
  plant::FlightModel model;
  model.plant = kind;
  model.duration_s = 4.0;
  model.initial.pos_W_m = core::Vec3(0.0, 0.0, z_m);
  model.reference = std::make_shared<core::HoverReference>(model.initial.pos_W_m, 0.0);
  return model;
}

plant::FlightResult fly_dob(const plant::FlightModel& model) {
  core::ControllerPair pair = core::make_controller("dob", core::default_gains("dob"), model.vehicle);
  return plant::fly(model, *pair.position, *pair.attitude);
}

class Crash : public ::testing::TestWithParam<plant::PlantKind> {};

TEST_P(Crash, AllRotorsOffFallsFromItsHeightAndEndsCrashed) {
  // Hover at 3 m, the four rotors stop at once at t = 1 s. The body origin falls h = 3 - 0.05 m
  // (the box's half height) to the touch. Free fall: v = sqrt(2 g h) = 7.608 m/s at t = 1 +
  // sqrt(2 h / g) = 1.776 s. Quadratic drag k = 0.017 kg/m (m = 0.547 kg, terminal speed
  // vt = sqrt(m g / k) = 17.77 m/s) gives exactly v = vt sqrt(1 - exp(-2 g h / vt^2)) = 7.272 m/s.
  // The impact speed is the descent speed at the start of the contact step: at most g dt = 0.01
  // m/s under the speed at the touch.
  plant::FlightModel model = hover_at(3.0, GetParam());
  install(RotorOffParams{Schedule{1.0, std::nullopt}, std::nullopt, true}, model);
  const plant::FlightResult r = fly_dob(model);
  ASSERT_EQ(r.outcome, plant::FlightOutcome::crashed) << r.message;
  ASSERT_TRUE(r.impact.has_value());
  const double g = 9.81, h = 3.0 - plant::kBodyHalfHeight_m, k = 0.017, m = 0.547;
  const double v_free = std::sqrt(2.0 * g * h);
  const double vt2 = m * g / k;
  const double v_drag = std::sqrt(vt2 * (1.0 - std::exp(-2.0 * g * h / vt2)));
  EXPECT_LT(r.impact->speed_mps, v_free);
  EXPECT_NEAR(r.impact->speed_mps, v_drag, 0.02);
  // The fall time with drag: x(t) = (vt^2 / g) ln cosh(g t / vt) = h gives t = (vt / g)
  // acosh(exp(g h / vt^2)) = 0.78742 s, 11.9 ms longer than the drag-free sqrt(2 h / g) = 0.77552 s.
  // The impact is the end of the 1 ms physics step that touches: measured 0.788 s in both plants
  // (+0.58 ms); tolerance one physics step, a band wholly above the drag-free time.
  const double t_drag = std::sqrt(vt2) / g * std::acosh(std::exp(g * h / vt2));
  EXPECT_NEAR(r.impact->t_s - 1.0, t_drag, 1e-3);
  EXPECT_EQ(r.end_time_s, r.impact->t_s);
  EXPECT_NE(r.message.find("crashed"), std::string::npos) << r.message;
}

TEST_P(Crash, StartOnTheGroundIsNoCrash) {
  // Resting on the ground and climbing to 1 m: ground contact at 0 m/s, never a crash.
  plant::FlightModel model = hover_at(1.0, GetParam());
  model.initial.on_ground = true;
  const plant::FlightResult r = fly_dob(model);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  EXPECT_FALSE(r.impact.has_value());
}

TEST_P(Crash, ThresholdIsSettable) {
  // The same fall from 3 m (7.27 m/s) is a crash at the default 1 m/s and no crash when the limit
  // is 10 m/s: the vehicle then lies on the ground to the end of the flight.
  plant::FlightModel model = hover_at(3.0, GetParam());
  install(RotorOffParams{Schedule{1.0, std::nullopt}, std::nullopt, true}, model);
  model.crash.impact_speed_mps = 10.0;
  const plant::FlightResult r = fly_dob(model);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  EXPECT_LT(r.trace.back().pos_W_m.z(), plant::kBodyHalfHeight_m + 0.01);
}

TEST_P(Crash, OneRotorOffFlipsTheVehicleAndItCrashes) {
  // Rotor 0 stops: its opposite rotor's thrust is unbalanced, U3 = (F3 - F1) L with F1 = 0 rolls
  // the vehicle over in a fraction of a second, then it falls: crashed (not diverged), as PX4's
  // `failure motor off` is expected to end for a quadrotor without a failure-tolerant law.
  plant::FlightModel model = hover_at(3.0, GetParam());
  install(RotorOffParams{Schedule{1.0, std::nullopt}, 0, false}, model);
  const plant::FlightResult r = fly_dob(model);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::crashed) << r.message;
  ASSERT_TRUE(r.impact.has_value());
  EXPECT_GT(r.impact->t_s, 1.0);
  EXPECT_LT(r.impact->t_s, 3.0);
  EXPECT_NE(r.message.find("after a flip"), std::string::npos) << r.message;
  // The flip in the trace itself: R_WB(2,2) = cos(roll) cos(pitch) < 0, the body Z axis pointing
  // down, before the impact (measured down to -0.765 Bullet, -0.773 reference, at t = 1.42 s).
  double lowest_r22 = 1.0;
  for (const plant::TraceSample& t : r.trace)
    if (t.t_s < r.impact->t_s) lowest_r22 = std::min(lowest_r22, std::cos(t.euler_rad.x()) * std::cos(t.euler_rad.y()));
  EXPECT_LT(lowest_r22, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothPlants, Crash, ::testing::Values(plant::PlantKind::bullet, plant::PlantKind::reference),
                         [](const ::testing::TestParamInfo<plant::PlantKind>& p) { return std::string(plant::to_string(p.param)); });

TEST(Crash, FlipWithoutGroundIsADivergence) {
  // One rotor at full speed, the others at 1 RPM: the vehicle rolls over. Without a ground nothing
  // ends the fall, so the flip itself is the divergence.
  plant::FlightModel model = hover_at(1.0, plant::PlantKind::bullet);
  model.ground_enabled = false;
  plant::testing::ClockPositionController position(5.0);
  plant::testing::RecordingAttitudeController one_rotor(core::Vec4(8000.0, 1.0, 1.0, 1.0));
  const plant::FlightResult r = plant::fly(model, position, one_rotor);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::diverged);
  EXPECT_NE(r.message.find("flipped"), std::string::npos) << r.message;
  EXPECT_LT(r.end_time_s, 1.0);
}

}  // namespace
}  // namespace quadfault::faults
