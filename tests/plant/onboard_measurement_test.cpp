// What the on-board attitude controller reads (AttitudeMeasurement): attitude in both forms, the
// plant's gyro and accelerometer after the IMU perturbations, the Euler rates the gyro implies,
// and the rotor telemetry with its own lag.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "quadfault/core/attitude_kinematics.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/rotor_model.hpp"
#include "quadfault/plant/detail/rotor_telemetry.hpp"
#include "fake_controllers.hpp"

namespace quadfault::plant {
namespace {

using testing::IdlePosition;
using testing::MeasurementRecorder;

TEST(RotorTelemetry, RisesTo63PercentOfAStepAtItsTimeConstant) {
  // tau_t = 5 ms at dt = 1 ms: after 5 steps of a held step from 0 to 1000 RPM the report is
  // 1000 (1 - e^-1) = 632.12 RPM (exact discretisation: rounding only), after 15 steps 950.21.
  RotorTelemetry telemetry(0.005, 0.001, core::Vec4::Zero());
  for (int k = 0; k < 5; ++k) telemetry.update(core::Vec4::Constant(1000.0));
  EXPECT_NEAR(telemetry.speed_rpm()[0], 1000.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(telemetry.speed_rpm()[3], 632.1205588, 1e-6);
  for (int k = 0; k < 10; ++k) telemetry.update(core::Vec4::Constant(1000.0));
  EXPECT_NEAR(telemetry.speed_rpm()[1], 1000.0 * (1.0 - std::exp(-3.0)), 1e-9);
  RotorTelemetry ideal(0.0, 0.001, core::Vec4::Zero());
  ideal.update(core::Vec4(1.0, 2.0, 3.0, 4.0));
  EXPECT_EQ(ideal.speed_rpm(), core::Vec4(1.0, 2.0, 3.0, 4.0));
}

/// A constant gyro bias through the SensorPerturbation interface (a stand-in for sensor_noise).
class GyroBias final : public SensorPerturbation {
 public:
  explicit GyroBias(const core::Vec3& b) : b_(b) {}
  void perturb_onboard(double, std::mt19937_64&, core::AttitudeMeasurement& meas) noexcept override {
    meas.gyro_B_radps += b_;
  }

 private:
  core::Vec3 b_;
};

FlightModel hover_model(PlantKind plant, double duration_s) {
  FlightModel model;
  model.plant = plant;
  model.duration_s = duration_s;
  model.ground_enabled = false;
  model.trace_decimation = 2;  // every attitude tick (500 Hz of 1 kHz)
  model.reference = std::make_shared<core::HoverReference>(model.initial.pos_W_m);
  return model;
}

TEST(OnboardMeasurement, TelemetryFollowsTheRotorsBehindItsOwnLagInBothPlants) {
  // The vehicle starts in hover trim Omega0 and its rotors are commanded to c = Omega0 + 200 RPM.
  // The rotors follow eq 2 (tau = 17 ms), the telemetry lags them by tau_t = 5 ms more: for the
  // cascade of the two lags, y(t) = c + (Omega0 - c) (tau e^(-t/tau) - tau_t e^(-t/tau_t)) /
  // (tau - tau_t). The telemetry takes the rotor speed at the end of each 1 ms step, so it leads
  // the continuous cascade by about dt / 2: |Omega'| dt / 2 <= (200 / 0.017) 0.0005 = 5.9 RPM
  // (tolerance 6 RPM; measured 3.37 RPM in both plants). The attitude quaternion and Euler angles
  // describe one rotation.
  for (PlantKind kind : {PlantKind::bullet, PlantKind::reference}) {
    SCOPED_TRACE(std::string(to_string(kind)));
    const FlightModel model = hover_model(kind, 0.1);
    const double omega0 = model.rotor.hover_speed_rpm(model.vehicle.mass_kg, model.vehicle.gravity_mps2);
    const double c = omega0 + 200.0, tau = model.rates.rotor_time_constant_s,
                 tau_t = model.sensors.rotor_telemetry_time_constant_s;
    IdlePosition position;
    MeasurementRecorder attitude(core::Vec4::Constant(c));
    const FlightResult r = fly(model, position, attitude);
    ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
    ASSERT_EQ(attitude.count(), 51);
    double worst_rpm = 0.0;
    for (int i = 0; i < attitude.count(); ++i) {
      const core::AttitudeMeasurement& m = attitude.at(i);
      const double t = 0.002 * i;
      const double y = c + (omega0 - c) * (tau * std::exp(-t / tau) - tau_t * std::exp(-t / tau_t)) / (tau - tau_t);
      worst_rpm = std::max(worst_rpm, std::abs(m.rotor_speed_rpm[2] - y));
      EXPECT_LT((core::rotation_from_euler(m.euler_rad) - m.q_WB.toRotationMatrix()).norm(), 1e-12);
      EXPECT_EQ(m.euler_rad, r.trace[static_cast<std::size_t>(i)].euler_rad);
      EXPECT_LE(m.rotor_speed_rpm[0], r.trace[static_cast<std::size_t>(i)].rotor_speed_rpm[0] + 1e-9);  // behind the rotors
    }
    std::printf("%s: telemetry against the two-lag cascade: max error %.3f RPM\n", std::string(to_string(kind)).c_str(),
                worst_rpm);
    EXPECT_EQ(attitude.at(0).rotor_speed_rpm, core::Vec4::Constant(omega0));
    EXPECT_LT(worst_rpm, 6.0);
    // 10 ms in, the telemetry is still below the rotors' own speed.
    EXPECT_LT(attitude.at(5).rotor_speed_rpm[1], r.trace[5].rotor_speed_rpm[1]);
  }
}

TEST(OnboardMeasurement, ImuPerturbationsReachTheGyroAndTheEulerRatesFollowIt) {
  // Hover in trim (true rates 0, accelerometer (0, 0, g)): with a gyro bias b the controller reads
  // gyro = b and q' = W(q) b (at level attitude W = 1, so q' = b to rounding).
  for (PlantKind kind : {PlantKind::bullet, PlantKind::reference}) {
    SCOPED_TRACE(std::string(to_string(kind)));
    FlightModel model = hover_model(kind, 0.05);
    const core::Vec3 bias(0.01, -0.02, 0.03);
    model.sensor_faults.push_back([bias] { return std::make_unique<GyroBias>(bias); });
    const double omega0 = model.rotor.hover_speed_rpm(model.vehicle.mass_kg, model.vehicle.gravity_mps2);
    IdlePosition position;
    MeasurementRecorder attitude(core::Vec4::Constant(omega0));
    ASSERT_EQ(fly(model, position, attitude).outcome, FlightOutcome::completed);
    for (int i = 0; i < attitude.count(); ++i) {
      const core::AttitudeMeasurement& m = attitude.at(i);
      EXPECT_LT((m.gyro_B_radps - bias).norm(), 1e-9) << i;
      EXPECT_LT((m.euler_rate_radps - core::euler_rates_from_body_rates(m.euler_rad, m.gyro_B_radps)).norm(), 1e-15);
      EXPECT_LT((m.specific_force_B_mps2 - core::Vec3(0.0, 0.0, model.vehicle.gravity_mps2)).norm(), 1e-6) << i;
    }
  }
}

}  // namespace
}  // namespace quadfault::plant
