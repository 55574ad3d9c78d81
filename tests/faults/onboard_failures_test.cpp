// On-board sensor failures: gyro bias and drift, accelerometer bias, rotor-telemetry dropout and the
// on-board attitude-estimate bias. Their signature on what the attitude controller reads (a
// faulted flight against the same flight without the fault: the rotors are commanded fixed
// speeds, so both fly the same physics and differ only by the fault), and closed loop, the tilt
// an attitude-hold law settles at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../plant/fake_controllers.hpp"
#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/faults/accel_bias.hpp"
#include "quadfault/faults/attitude_estimate_bias.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/faults/gyro_bias.hpp"
#include "quadfault/faults/rotor_telemetry_dropout.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parser.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::faults {
namespace {

using plant::testing::IdlePosition;
using plant::testing::MeasurementRecorder;

constexpr double kAttitudeDt_s = 0.002;  // 500 Hz

/// Hover at 1 m with the ground off, for duration_s, on `kind`.
plant::FlightModel hover_model(plant::PlantKind kind, double duration_s) {
  plant::FlightModel model;
  model.plant = kind;
  model.duration_s = duration_s;
  model.ground_enabled = false;
  model.reference = std::make_shared<core::HoverReference>(model.initial.pos_W_m, 0.0);
  return model;
}

/// Every measurement of a flight whose rotors are held at hover trim + (5, 0, -5, 2) RPM (the
/// vehicle pitches and yaws slowly, so the gyro is not zero), with `fault` installed if given.
std::vector<core::AttitudeMeasurement> measurements(plant::PlantKind kind, const FaultSpec* fault) {
  plant::FlightModel model = hover_model(kind, 1.0);
  if (fault) install(*fault, model);
  const double omega0 = model.rotor.hover_speed_rpm(model.vehicle.mass_kg, model.vehicle.gravity_mps2);
  IdlePosition position;
  MeasurementRecorder attitude(core::Vec4(omega0 + 5.0, omega0, omega0 - 5.0, omega0 + 2.0));
  const plant::FlightResult r = plant::fly(model, position, attitude);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  std::vector<core::AttitudeMeasurement> out;
  for (int i = 0; i < attitude.count(); ++i) out.push_back(attitude.at(i));
  return out;
}

/// The attitude step i is at t = 0.002 i; the windows below start and end between two steps.
double t_of(std::size_t i) { return kAttitudeDt_s * static_cast<double>(i); }

class OnboardFailure : public ::testing::TestWithParam<plant::PlantKind> {};

TEST_P(OnboardFailure, GyroBiasAndDriftOffsetTheGyroExactlyInTheWindowAndNowhereElse) {
  // Window [0.201, 0.601) s: steps 101..300. In it gyro = truth + b + d (t - 0.201) (rounding
  // only: 1e-12); outside, the bytes of the flight without the fault. The attitude is the ideal
  // AHRS's (not fed by the gyro): identical. The Euler rates are W(q) gyro of the biased gyro.
  const core::Vec3 b(0.01, -0.02, 0.03), d(0.1, 0.0, -0.05);
  const FaultSpec fault = GyroBiasParams{Schedule{0.201, 0.601}, b, d};
  const auto nominal = measurements(GetParam(), nullptr), faulted = measurements(GetParam(), &fault);
  ASSERT_EQ(nominal.size(), 501u);
  ASSERT_EQ(faulted.size(), nominal.size());
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const double t = t_of(i);
    const bool in = t >= 0.201 && t < 0.601;
    EXPECT_EQ(in, i >= 101 && i <= 300) << i;
    const core::Vec3 offset = faulted[i].gyro_B_radps - nominal[i].gyro_B_radps;
    if (in) EXPECT_LT((offset - (b + d * (t - 0.201))).norm(), 1e-12) << i;
    else EXPECT_EQ(offset, core::Vec3::Zero()) << i;
    EXPECT_EQ(faulted[i].euler_rad, nominal[i].euler_rad) << i;
    EXPECT_EQ(faulted[i].specific_force_B_mps2, nominal[i].specific_force_B_mps2) << i;
    EXPECT_LT((faulted[i].euler_rate_radps -
               core::euler_rates_from_body_rates(faulted[i].euler_rad, faulted[i].gyro_B_radps)).norm(), 1e-15);
  }
  EXPECT_GT(nominal[300].gyro_B_radps.norm(), 1e-3);  // the vehicle turns: the truth is not zero
}

TEST_P(OnboardFailure, AccelBiasOffsetsTheSpecificForceExactlyInTheWindowAndNowhereElse) {
  const core::Vec3 b(0.5, -0.2, 0.1), d(0.0, 0.4, 0.0);
  const FaultSpec fault = AccelBiasParams{Schedule{0.101, std::nullopt}, b, d};
  const auto nominal = measurements(GetParam(), nullptr), faulted = measurements(GetParam(), &fault);
  ASSERT_EQ(faulted.size(), nominal.size());
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const double t = t_of(i);
    const core::Vec3 offset = faulted[i].specific_force_B_mps2 - nominal[i].specific_force_B_mps2;
    if (i >= 51) EXPECT_LT((offset - (b + d * (t - 0.101))).norm(), 1e-12) << i;
    else EXPECT_EQ(offset, core::Vec3::Zero()) << i;
    EXPECT_EQ(faulted[i].gyro_B_radps, nominal[i].gyro_B_radps) << i;
  }
}

TEST_P(OnboardFailure, TelemetryDropoutHoldsTheLastReportInItsWindowAndSaysStale) {
  // The rotors leave trim at t = 0 towards their commands (eq 2, tau = 17 ms) and the telemetry
  // follows behind its 5 ms lag, so it changes through the window [0.019, 0.0491) s (steps 10..24):
  // the controller reads the report of step 9 (t = 0.018 s) throughout, aged t - 0.018; from step
  // 25 on it reads the current report again (the ESCs kept estimating), age 0.
  const FaultSpec fault = RotorTelemetryDropoutParams{Schedule{0.019, 0.0491}};
  const auto nominal = measurements(GetParam(), nullptr), faulted = measurements(GetParam(), &fault);
  ASSERT_EQ(faulted.size(), nominal.size());
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    if (i >= 10 && i <= 24) {
      EXPECT_EQ(faulted[i].rotor_speed_rpm, nominal[9].rotor_speed_rpm) << i;
      EXPECT_NEAR(faulted[i].rotor_speed_age_s, t_of(i) - 0.018, 1e-15) << i;
    } else {
      EXPECT_EQ(faulted[i].rotor_speed_rpm, nominal[i].rotor_speed_rpm) << i;
      EXPECT_EQ(faulted[i].rotor_speed_age_s, 0.0) << i;
    }
    EXPECT_EQ(faulted[i].gyro_B_radps, nominal[i].gyro_B_radps) << i;
  }
  // Not vacuous: the current report moved meanwhile. Rotor 1 is commanded trim + 5 RPM; the cascade
  // of the two lags (onboard_measurement_test) puts it at trim + 5 (1 - 0.480) = +2.60 RPM at
  // 0.018 s and +5 (1 - 0.084) = +4.58 RPM at 0.048 s: 1.98 RPM apart (measured 1.93).
  EXPECT_GT(std::abs(nominal[24].rotor_speed_rpm[0] - nominal[9].rotor_speed_rpm[0]), 1.5);
}

TEST_P(OnboardFailure, AttitudeEstimateBiasTurnsTheReadAttitudeByTheWorldFrameError) {
  // From 0.301 s (step 151): R_read = Exp([e]x) R_true, its Euler angles those of R_read; the gyro
  // is the true one (a constant world-frame error implies the same body rates).
  const core::Vec3 e(0.03, -0.02, 0.1);
  const FaultSpec fault = AttitudeEstimateBiasParams{Schedule{0.301, std::nullopt}, e};
  const auto nominal = measurements(GetParam(), nullptr), faulted = measurements(GetParam(), &fault);
  ASSERT_EQ(faulted.size(), nominal.size());
  const core::Mat3 E = Eigen::AngleAxisd(e.norm(), e.normalized()).toRotationMatrix();
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const core::Mat3 R_read = faulted[i].q_WB.toRotationMatrix(), R_true = nominal[i].q_WB.toRotationMatrix();
    if (i >= 151) EXPECT_LT((R_read - E * R_true).norm(), 1e-12) << i;
    else EXPECT_EQ(faulted[i].q_WB.coeffs(), nominal[i].q_WB.coeffs()) << i;
    EXPECT_LT((core::rotation_from_euler(faulted[i].euler_rad) - R_read).norm(), 1e-12) << i;
    EXPECT_EQ(faulted[i].gyro_B_radps, nominal[i].gyro_B_radps) << i;
    EXPECT_LT((faulted[i].euler_rate_radps -
               core::euler_rates_from_body_rates(faulted[i].euler_rad, faulted[i].gyro_B_radps)).norm(), 1e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(BothPlants, OnboardFailure,
                         ::testing::Values(plant::PlantKind::bullet, plant::PlantKind::reference),
                         [](const ::testing::TestParamInfo<plant::PlantKind>& p) { return std::string(plant::to_string(p.param)); });

/// The true Euler angles at the end of an 8 s attitude-hold flight: the ground station sends
/// nothing (IdlePosition), so the vehicle holds its initial command (level, thrust m g) with the
/// registered attitude loop of `controller`, with `fault` from 0.5 s.
core::Vec3 held_attitude(const std::string& controller, const FaultSpec& fault) {
  plant::FlightModel model = hover_model(plant::PlantKind::reference, 8.0);
  install(fault, model);
  core::ControllerPair pair = core::make_controller(controller, core::default_gains(controller), model.vehicle);
  IdlePosition position;
  const plant::FlightResult r = plant::fly(model, position, *pair.attitude);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::completed) << controller << ": " << r.message;
  return r.trace.back().euler_rad;
}

TEST(AttitudeEstimateBias, AnAttitudeHoldLawTiltsTheTrueVehicleByMinusTheError) {
  // Every registered law drives the attitude it reads to its command: Exp([e]x) R_true = I, so
  // R_true = Exp(-[e]x) = Rx(-0.05): roll -0.05 rad, pitch and yaw 0. No torque acts at
  // equilibrium (drag acts at the centre of mass), so it is exact; 7.5 s after onset the
  // transients are gone to 1e-6 rad (measured below 1e-9 for every law but pid, 8.4e-8 for pid,
  // whose rate integral is the slowest: 2.9e-5 rad still 2.5 s after onset).
  const FaultSpec fault = AttitudeEstimateBiasParams{Schedule{0.5, std::nullopt}, core::Vec3(0.05, 0.0, 0.0)};
  for (const std::string& controller : core::controller_names()) {
    const core::Vec3 q = held_attitude(controller, fault);
    std::printf("%s: held attitude (%.9f, %.9f, %.9f) rad\n", controller.c_str(), q.x(), q.y(), q.z());
    EXPECT_NEAR(q.x(), -0.05, 1e-6) << controller;
    EXPECT_NEAR(q.y(), 0.0, 1e-6) << controller;
    EXPECT_NEAR(q.z(), 0.0, 1e-6) << controller;
  }
}

TEST(GyroBias, AnAttitudeHoldLawSettlesAtTheTiltItsGainsPredict) {
  // A roll-rate bias b = 0.1 rad/s, the true vehicle at rest at equilibrium (zero torque):
  //  - dob, bs (eq 23-24, on q' = W gyro = b at level): u = -kr (b + ka phi) = 0, phi = -b / ka
  //    = -0.1 / 10 = -0.01 rad;
  //  - se3 (Lee eq 16, 21-22): kR e_R + kOmega b = 0 with e_R = sin(phi): phi = asin(-b kOmega /
  //    kR) = asin(-0.1 46.64 / 544) = -0.0085737 rad;
  //  - pid (PX4): the rate loop's integral makes the measured rate its setpoint MC_ROLL_P (0 -
  //    phi), phi = -b / 6.5 = -0.0153846 rad (the quaternion error's 2 sin(phi/2) against phi:
  //    3e-7 relative).
  // Tolerance 1e-6 rad, 7.5 s after onset (measured: dob, bs, se3 within 1e-9; pid 1.2e-7, its
  // rate integral the slowest).
  const FaultSpec fault = GyroBiasParams{Schedule{0.5, std::nullopt}, core::Vec3(0.1, 0.0, 0.0), core::Vec3::Zero()};
  const struct { const char* controller; double roll_rad; } expected[] = {
      {"dob", -0.01}, {"bs", -0.01}, {"se3", std::asin(-0.1 * 46.64 / 544.0)}, {"pid", -0.1 / 6.5}};
  for (const auto& [controller, roll_rad] : expected) {
    const core::Vec3 q = held_attitude(controller, fault);
    std::printf("%s: held attitude (%.9f, %.9f, %.9f) rad, predicted roll %.9f\n", controller, q.x(), q.y(), q.z(),
                roll_rad);
    EXPECT_NEAR(q.x(), roll_rad, 1e-6) << controller;
    EXPECT_NEAR(q.y(), 0.0, 1e-6) << controller;
  }
}

/// The largest difference of the rotor speeds (RPM) and whether the positions are identical at
/// every sample, between a failures-catalog study flown with `controller` in the reference plant
/// and the same study without its faults.
struct AgainstFaultFree {
  double max_rotor_rpm = 0.0;
  bool same_positions = true;
};

AgainstFaultFree against_fault_free(const std::string& study, const std::string& controller) {
  Scenario scenario = parse_scenario_file(std::string(QUADFAULT_SOURCE_DIR) + "/faults/failures/" + study + ".yaml");
  EXPECT_EQ(scenario.faults.size(), 1u);
  plant::FlightModel faulted = make_flight_model(scenario);
  scenario.faults.clear();
  plant::FlightModel clean = make_flight_model(scenario);
  faulted.plant = clean.plant = plant::PlantKind::reference;
  core::ControllerPair a = core::make_controller(controller, core::default_gains(controller), faulted.vehicle);
  core::ControllerPair b = core::make_controller(controller, core::default_gains(controller), clean.vehicle);
  const plant::FlightResult with = plant::fly(faulted, *a.position, *a.attitude);
  const plant::FlightResult without = plant::fly(clean, *b.position, *b.attitude);
  EXPECT_EQ(with.outcome, plant::FlightOutcome::completed) << with.message;
  AgainstFaultFree out;
  EXPECT_EQ(with.trace.size(), without.trace.size());
  for (std::size_t i = 0; i < std::min(with.trace.size(), without.trace.size()); ++i) {
    out.same_positions = out.same_positions && with.trace[i].pos_W_m == without.trace[i].pos_W_m;
    out.max_rotor_rpm = std::max(
        out.max_rotor_rpm, (with.trace[i].rotor_speed_rpm - without.trace[i].rotor_speed_rpm).cwiseAbs().maxCoeff());
  }
  return out;
}

TEST(OnboardFailure, AccelerometerAndTelemetryFaultsReachOnlyTheLawsThatReadThem) {
  // The failures catalog's expectation for accel-bias and telemetry-dropout (and README's): dob
  // and bs read the Euler angles and rates, pid and se3 the quaternion and gyro, no registered law
  // the specific force, and only indi the rotor telemetry (its increments start from the reported
  // speeds, eq 8-11). A law's flight under a fault of a sensor it does not read is the fault-free
  // flight, sample for sample; indi's rotor speeds through the dropout differ by hundreds of RPM
  // (measured 848). A new law that reads one of them is named here, and in those READMEs.
  const std::map<std::string, std::string> reads_the_faulted_sensor = {{"telemetry-dropout-step", "indi"}};
  for (const std::string study : {"accel-bias-step", "telemetry-dropout-step"})
    for (const std::string& controller : core::controller_names()) {
      const AgainstFaultFree d = against_fault_free(study, controller);
      const auto reader = reads_the_faulted_sensor.find(study);
      if (reader != reads_the_faulted_sensor.end() && reader->second == controller) {
        std::printf("%s through %s: rotor speeds differ by up to %.3f RPM\n", controller.c_str(), study.c_str(),
                    d.max_rotor_rpm);
        EXPECT_GT(d.max_rotor_rpm, 100.0) << study << " " << controller;
      } else {
        EXPECT_TRUE(d.same_positions) << study << " " << controller << " reads the faulted sensor";
        EXPECT_EQ(d.max_rotor_rpm, 0.0) << study << " " << controller << " reads the faulted sensor";
      }
    }
}

TEST(OnboardFailureParams, RejectOutOfRangeValues) {
  EXPECT_THROW(GyroBias({Schedule{0.0, std::nullopt}, core::Vec3(2.0, 0.0, 0.0), core::Vec3::Zero()}), InvalidParameter);
  EXPECT_THROW(GyroBias({Schedule{0.0, std::nullopt}, core::Vec3::Zero(), core::Vec3(0.0, 0.0, NAN)}), InvalidParameter);
  EXPECT_THROW(AccelBias({Schedule{0.0, std::nullopt}, core::Vec3(0.0, 11.0, 0.0), core::Vec3::Zero()}), InvalidParameter);
  EXPECT_THROW(RotorTelemetryDropout({Schedule{1.0, 0.5}}), InvalidParameter);
  EXPECT_THROW(AttitudeEstimateBias({Schedule{0.0, std::nullopt}, core::Vec3(0.0, 0.6, 0.0)}), InvalidParameter);
}

}  // namespace
}  // namespace quadfault::faults
