// Motion-capture dropout, freeze, position bias (step and drift) and attitude bias: their effect on
// the samples the ground station gets (MotionCapture) and, closed loop, on the flight.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/faults/attitude_bias.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/mocap_dropout.hpp"
#include "quadfault/faults/mocap_freeze.hpp"
#include "quadfault/faults/position_bias.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/detail/motion_capture.hpp"

namespace quadfault::faults {
namespace {

constexpr double kPeriod_s = 0.005;  // 200 Hz motion capture

/// The vehicle moving at 1 m/s along X: the true pose of sample k.
core::Vec3 true_pos(int k) { return core::Vec3(kPeriod_s * k, 0.0, 1.0); }

struct Sampled {
  std::vector<core::PositionMeasurement> meas;
  std::vector<bool> stale;
  std::vector<double> age_s;
};

/// Samples the moving vehicle 200 times (1 s) through one perturbation.
Sampled sample_through(std::unique_ptr<plant::SensorPerturbation> p) {
  plant::MotionCapture mocap(kPeriod_s, 3, 0.0, 0.0);
  std::vector<std::unique_ptr<plant::SensorPerturbation>> list;
  list.push_back(std::move(p));
  std::mt19937_64 rng(1);
  Sampled out;
  for (int k = 0; k < 200; ++k) {
    const double t_s = kPeriod_s * k;
    mocap.sample(t_s, true_pos(k), core::Vec3(0.0, 0.0, 0.1), rng, list);
    out.meas.push_back(mocap.measurement());
    out.stale.push_back(mocap.stale());
    out.age_s.push_back(mocap.age_s(t_s));
  }
  return out;
}

TEST(MocapDropout, NoNewSamplesInItsWindowAndTheGroundStationSaysStale) {
  // Window [0.3, 0.5) s = samples 60..99. The ground station keeps sample 59 (x = 0.295 m,
  // v = 1 m/s) and is stale, the sample's age growing by 5 ms per due sample; from sample 100 on it
  // is fresh, and the velocity (held over the first new sample) is the slope again from 102 on.
  const Sampled s = sample_through(std::make_unique<MocapDropout>(MocapDropoutParams{Schedule{0.3, 0.5}}));
  for (int k = 60; k < 100; ++k) {
    EXPECT_EQ(s.meas[k].pos_W_m, s.meas[59].pos_W_m) << k;
    EXPECT_EQ(s.meas[k].vel_W_mps, s.meas[59].vel_W_mps) << k;
    EXPECT_TRUE(s.stale[k]) << k;
    EXPECT_NEAR(s.age_s[k], kPeriod_s * (k - 59), 1e-12) << k;
  }
  EXPECT_NEAR(s.meas[59].pos_W_m.x(), 0.295, 1e-12);
  EXPECT_NEAR(s.meas[59].vel_W_mps.x(), 1.0, 1e-9);
  EXPECT_FALSE(s.stale[59]);
  EXPECT_FALSE(s.stale[100]);
  EXPECT_EQ(s.age_s[100], 0.0);
  EXPECT_NEAR(s.meas[100].pos_W_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.meas[100].vel_W_mps.x(), 1.0, 1e-9);  // held
  EXPECT_NEAR(s.meas[102].vel_W_mps.x(), 1.0, 1e-9);  // the slope over samples 100-102
}

TEST(MocapFreeze, RepeatsTheFirstSampleOfItsWindowAndTheVelocityFallsToZero) {
  // Window [0.3, 0.5): every sample repeats sample 60 (x = 0.3 m); the 3-sample slope is zero from
  // sample 62 on; the samples keep coming, so the ground station is not stale.
  const Sampled s = sample_through(std::make_unique<MocapFreeze>(MocapFreezeParams{Schedule{0.3, 0.5}}));
  for (int k = 60; k < 100; ++k) {
    EXPECT_NEAR(s.meas[k].pos_W_m.x(), 0.3, 1e-12) << k;
    EXPECT_FALSE(s.stale[k]);
  }
  EXPECT_NEAR(s.meas[61].vel_W_mps.x(), 0.5, 1e-9);  // (x60 - x59... ) slope over 59, 60, 60: (0.3 - 0.295) / 0.01
  for (int k = 62; k < 100; ++k) EXPECT_EQ(s.meas[k].vel_W_mps.x(), 0.0) << k;
  EXPECT_NEAR(s.meas[100].pos_W_m.x(), 0.5, 1e-12);
}

TEST(PositionBias, AddsTheStepAndTheDriftFromOnset) {
  // bias 0.1 m in Y and a drift of 0.2 m/s in X from 0.5 s: at sample 150 (t = 0.75 s) the sample is
  // off by (0.2 x 0.25, 0.1, 0) = (0.05, 0.1, 0) m; before onset it is exact. The drift shows in the
  // velocity estimate too: 1 + 0.2 m/s.
  const Sampled s = sample_through(std::make_unique<PositionBias>(
      PositionBiasParams{Schedule{0.5, std::nullopt}, core::Vec3(0.0, 0.1, 0.0), core::Vec3(0.2, 0.0, 0.0)}));
  EXPECT_EQ(s.meas[99].pos_W_m, true_pos(99));
  const core::Vec3 off = s.meas[150].pos_W_m - true_pos(150);
  EXPECT_NEAR(off.x(), 0.05, 1e-12);
  EXPECT_NEAR(off.y(), 0.1, 1e-12);
  EXPECT_NEAR(s.meas[150].vel_W_mps.x(), 1.2, 1e-9);
}

TEST(AttitudeBias, OffsetsTheReportedEulerAngles) {
  const Sampled s = sample_through(std::make_unique<AttitudeBias>(
      AttitudeBiasParams{Schedule{0.5, std::nullopt}, core::Vec3(0.02, -0.01, 0.05)}));
  EXPECT_EQ(s.meas[99].euler_rad, core::Vec3(0.0, 0.0, 0.1));
  EXPECT_NEAR(s.meas[100].euler_rad.x(), 0.02, 1e-15);
  EXPECT_NEAR(s.meas[100].euler_rad.y(), -0.01, 1e-15);
  EXPECT_NEAR(s.meas[100].euler_rad.z(), 0.15, 1e-15);
}

TEST(PositionBias, ClosedLoopTheVehicleSettlesOffByMinusTheBias) {
  // Hover at (0, 0, 1), the position reads 0.1 m too far in X from t = 1 s: the loop drives the
  // measured position to the reference, so the true X settles at -0.1 m. se3 is a PD on position
  // (no integral whose slow tail would linger, as dob's does: -0.106 m after 40 s), so its
  // equilibrium is exact; 7 s after the step it is within 1e-4 m (measured -0.1000 from t = 3 s).
  plant::FlightModel model;
  model.plant = plant::PlantKind::reference;
  model.duration_s = 8.0;
  model.reference = std::make_shared<core::HoverReference>(model.initial.pos_W_m, 0.0);
  install(PositionBiasParams{Schedule{1.0, std::nullopt}, core::Vec3(0.1, 0.0, 0.0), core::Vec3::Zero()}, model);
  core::ControllerPair pair = core::make_controller("se3", core::default_gains("se3"), model.vehicle);
  const plant::FlightResult r = plant::fly(model, *pair.position, *pair.attitude);
  ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  EXPECT_NEAR(r.trace.back().pos_W_m.x(), -0.1, 1e-4);
}

TEST(MocapDropout, FlightTraceShowsTheStaleWindow) {
  // A 0.2 s dropout from 2 s in a hover flight: the trace's mocap_age_s is 0 before, grows with
  // the time since the last sample (1.995 s) inside the window, and is 0 again after it.
  plant::FlightModel model;
  model.plant = plant::PlantKind::reference;
  model.duration_s = 3.0;
  model.reference = std::make_shared<core::HoverReference>(model.initial.pos_W_m, 0.0);
  install(MocapDropoutParams{Schedule{2.0, 2.2}}, model);
  core::ControllerPair pair = core::make_controller("dob", core::default_gains("dob"), model.vehicle);
  const plant::FlightResult r = plant::fly(model, *pair.position, *pair.attitude);
  ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  int inside = 0;
  for (const plant::TraceSample& s : r.trace) {
    if (s.t_s >= 2.0 && s.t_s < 2.2 - 1e-9) {
      EXPECT_NEAR(s.mocap_age_s, s.t_s - 1.995, 1e-9) << s.t_s;
      ++inside;
    } else {
      EXPECT_EQ(s.mocap_age_s, 0.0) << s.t_s;
    }
  }
  EXPECT_EQ(inside, 10);  // trace at 50 Hz: 2.00, 2.02, ..., 2.18
}

TEST(SensorFailureParams, RejectOutOfRangeValues) {
  EXPECT_THROW(PositionBias({Schedule{0.0, std::nullopt}, core::Vec3(20.0, 0.0, 0.0), core::Vec3::Zero()}), InvalidParameter);
  EXPECT_THROW(AttitudeBias({Schedule{0.0, std::nullopt}, core::Vec3(0.0, 1.0, 0.0)}), InvalidParameter);
  EXPECT_THROW(MocapDropout({Schedule{1.0, 0.5}}), InvalidParameter);
}

}  // namespace
}  // namespace quadfault::faults
