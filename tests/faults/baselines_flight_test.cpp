// The three baselines (pid, se3, indi; issue 13) in closed loop: hover trim in both plants, a
// linearised loop's design numbers observed in a small step, every catalog study in both plants,
// and the property each law is known for, shown in a flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "paper_catalog.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parser.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {
namespace {

plant::FlightResult fly_named(const plant::FlightModel& config, std::string_view controller,
                              const core::GainSet& gains) {
  core::ControllerPair pair = core::make_controller(controller, gains, config.vehicle);
  return plant::fly(config, *pair.position, *pair.attitude);
}
plant::FlightResult fly_named(const plant::FlightModel& config, std::string_view controller) {
  return fly_named(config, controller, core::default_gains(controller));
}

Scenario scenario_file(const std::string& path) { return parse_scenario_file(path); }

/// Hovering at (0, 0, 1) m with the reference held there, no fault, no noise.
plant::FlightModel hover_config(plant::PlantKind plant, double duration_s) {
  plant::FlightModel config;
  config.plant = plant;
  config.duration_s = duration_s;
  config.trace_decimation = 10;
  config.reference = std::make_shared<core::StepReference>(config.initial.pos_W_m, config.initial.pos_W_m, 0.0);
  return config;
}

TEST(BaselineFlight, HoverTrimIsExactInBothPlants) {
  // At the set-point every registered law commands exactly m g with no torque (hand-derived for
  // the baselines in tests/core/baseline_laws_test.cpp, for dob and bs in tests/core/), the
  // allocation turns m g / 4 into the hover speed through the inverse of eq 34, so the vehicle
  // must stay put. Measured: |dpos| = 0 and the rotor speeds exactly the hover speed, for each of
  // the registered laws in both plants (dob, bs, bs-hi, pid, se3, indi at this writing).
  const double hover_rpm = core::RotorCurve{}.speed_for_thrust_rpm(0.25 * 0.547 * 9.81);
  for (const plant::PlantKind kind : {plant::PlantKind::bullet, plant::PlantKind::reference})
    for (const std::string& name : core::controller_names()) {
      SCOPED_TRACE(name + " " + std::string(plant::to_string(kind)));
      const plant::FlightModel config = hover_config(kind, 5.0);
      const plant::FlightResult r = fly_named(config, name);
      ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
      double max_dev_m = 0.0, max_rpm_dev = 0.0;
      for (const plant::TraceSample& t : r.trace) {
        max_dev_m = std::max(max_dev_m, (t.pos_W_m - config.initial.pos_W_m).norm());
        max_rpm_dev = std::max(max_rpm_dev, (t.rotor_speed_rpm.array() - hover_rpm).abs().maxCoeff());
      }
      EXPECT_LT(max_dev_m, 1e-9);
      EXPECT_LT(max_rpm_dev, 1e-6);
    }
}

/// Sends one fixed attitude command (the attitude loop's step input) from the ground station.
class FixedCommand final : public core::PositionController {
 public:
  explicit FixedCommand(core::AttitudeCommand cmd) : cmd_(cmd) {}
  std::string_view name() const noexcept override { return "fixed-command"; }
  void reset(const core::PositionMeasurement&) noexcept override {}
  bool step(const core::PositionMeasurement&, const core::Reference&, double, core::AttitudeCommand& cmd) noexcept override {
    cmd = cmd_;
    return true;
  }
  core::Vec3 disturbance_estimate_W_mps2() const noexcept override { return core::Vec3::Zero(); }

 private:
  core::AttitudeCommand cmd_;
};

/// A roll step of roll_d from hover, flown by `controller`'s attitude part alone (Bullet plant at
/// 1 kHz, 500 Hz on board, the trace at every physics step): its 10-90 % rise time and peak as a
/// fraction of the step.
struct AttitudeStep {
  double rise_s = -1.0;  ///< 10-90 % of the step
  double peak = 0.0;     ///< the largest angle, over the step
  double peak_s = 0.0;   ///< when it was reached
};
/// A held attitude command of euler_d from hover (thrust m g / cos(roll)), the attitude loop of
/// `controller` alone, Bullet plant at 1 kHz, 500 Hz on board; the response of angle `axis`.
AttitudeStep fly_attitude_step(std::string_view controller, const core::Vec3& euler_d, int axis, double duration_s) {
  plant::FlightModel config = hover_config(plant::PlantKind::bullet, duration_s);
  config.trace_decimation = 1;
  FixedCommand ground(core::AttitudeCommand::from_euler(euler_d, 0.547 * 9.81 / std::cos(euler_d.x())));
  core::ControllerPair pair = core::make_controller(controller, core::default_gains(controller), config.vehicle);
  const plant::FlightResult r = plant::fly(config, ground, *pair.attitude);
  EXPECT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  double t10 = -1.0, t90 = -1.0;
  AttitudeStep step;
  for (const plant::TraceSample& t : r.trace) {
    const double p = t.euler_rad[axis] / euler_d[axis];
    if (t10 < 0.0 && p >= 0.1) t10 = t.t_s;
    if (t90 < 0.0 && p >= 0.9) t90 = t.t_s;
    if (p > step.peak) step.peak = p, step.peak_s = t.t_s;
  }
  if (t10 > 0.0 && t90 > 0.0) step.rise_s = t90 - t10;
  return step;
}
AttitudeStep fly_roll_step(std::string_view controller, double roll_d, double duration_s) {
  return fly_attitude_step(controller, core::Vec3(roll_d, 0.0, 0.0), 0, duration_s);
}

TEST(BaselineFlight, PaperYawLoopIsLightlyDampedAsEq25And35Predict) {
  // The paper's attitude law on yaw (eq 23-24, ka = 10, kr = 12) through the mixer of eq 25 / 37
  // (k_psi = 40 RPM per scaled unit) and the drag torque of eq 35 (M = 1.2e-6 Omega^1.25): at hover
  // (2784.75 RPM) one scaled unit gives 4 (1.25 1.2e-6 2784.75^0.25) 40 / Izz = 0.3006 rad/s^2
  // (Izz = 0.0058), so psi'' = 0.3006 u, u = -12 (psi' + 10 (psi - psi_d)): omega_n = 6.01 rad/s,
  // zeta = 0.30, where roll and pitch have 19.6 rad/s and 0.98. Behind the rotor lag of eq 2
  // (tau = 0.017 s) the linear model below peaks at 1.437 of the step at 0.545 s (1.372 without it).
  const double b = 4.0 * 1.25 * 1.2e-6 * std::pow(2784.75, 0.25) * 40.0 / 0.0058;
  double model_peak = 0.0, model_peak_s = 0.0;
  {
    double psi = 0.0, r = 0.0, a = 0.0, t = 0.0;
    const double dt = 1e-5;
    for (int k = 0; k < 200000; ++k) {
      a += dt * (b * -12.0 * (r + 10.0 * (psi - 1.0)) - a) / 0.017;
      r += dt * a;
      psi += dt * r;
      t += dt;
      if (psi > model_peak) model_peak = psi, model_peak_s = t;
    }
  }
  EXPECT_NEAR(b, 0.3006, 0.0001);
  EXPECT_NEAR(model_peak, 1.437, 0.001);
  EXPECT_NEAR(model_peak_s, 0.545, 0.001);

  // Flown: a 0.1 rad yaw command from the ground station, which reaches the vehicle after the
  // link's 0.04 s. Measured: peak 1.4386 at 0.583 s (the model, 0.04 s later: 0.5845 s).
  const AttitudeStep flown = fly_attitude_step("dob", core::Vec3(0.0, 0.0, 0.1), 2, 2.0);
  const double link_delay_s = plant::LoopRates{}.link_delay_s;
  std::printf("dob yaw step: peak %.4f at %.4f s (model %.4f at %.4f s after the link delay)\n", flown.peak,
              flown.peak_s, model_peak, model_peak_s + link_delay_s);
  // Tolerances: the peak to 0.005 of the step (measured 0.002: the rotor curves' nonlinearity over
  // a 0.1 rad step); its time to 5 ms (the trace's 1 ms sampling and the 2 ms on-board hold).
  EXPECT_NEAR(flown.peak, model_peak, 0.005);
  EXPECT_NEAR(flown.peak_s, model_peak_s + link_delay_s, 0.005);
}

TEST(BaselineFlight, Se3AttitudeStepHasThePredictedRiseTimeAndNoOvershoot) {
  // Linearised roll loop of Lee's eq 16 with the gains per unit inertia (k_R = 544, k_Omega = 46.64)
  // behind the rotor lag of eq 2 (tau = 0.017 s, on the torque for a small step):
  //   tau phi''' + phi'' + 46.64 phi' + 544 phi = 544 phi_d,
  // poles -15.4 and -21.7 +- 40.1j: integrated below (Euler, 1e-5 s), 10-90 % rise 0.1285 s and no
  // overshoot. Without the lag it would be 0.1439 s (zeta = 1, 3.36 / omega_n). The flight: a
  // 0.05 rad roll command from hover, Bullet plant at 1 kHz, 500 Hz on board.
  double model_rise_s = 0.0;
  {
    double th = 0.0, w = 0.0, a = 0.0, t = 0.0, t10 = -1.0, t90 = -1.0;
    const double dt = 1e-5;
    for (int k = 0; k < 100000; ++k) {
      a += dt * ((544.0 * (1.0 - th) - 46.64 * w) - a) / 0.017;
      w += dt * a;
      th += dt * w;
      t += dt;
      if (t10 < 0.0 && th >= 0.1) t10 = t;
      if (t90 < 0.0 && th >= 0.9) t90 = t;
    }
    model_rise_s = t90 - t10;
  }
  EXPECT_NEAR(model_rise_s, 0.1285, 0.001);

  const AttitudeStep flown = fly_roll_step("se3", 0.05, 0.8);
  ASSERT_GT(flown.rise_s, 0.0);
  const double peak = flown.peak;
  std::printf("se3 roll step: rise %.4f s (model %.4f s), peak %.4f of the step\n", flown.rise_s, model_rise_s, peak);
  // Tolerance: the 1 ms trace sampling on each crossing and the 2 ms on-board hold: 5 ms.
  EXPECT_NEAR(flown.rise_s, model_rise_s, 0.005);
  EXPECT_LT(peak, 1.005);  // no overshoot (0.5 %: the step's own sampling and the thrust nonlinearity)
  EXPECT_GT(peak, 0.98);
}

TEST(BaselineFlight, PidRateLoopBandwidthAndRollStepMatchTheLinearModel) {
  // PX4's roll cascade in N m (px4_attitude_control.hpp): Omega_sp = 6.5 e (A3), normalised torque
  // 0.15 (Omega_sp - Omega) + i - 0.003 Omega'_f (R1, i' = 0.2 (Omega_sp - Omega)), times the torque
  // scale L F(Omega_max) = 0.2 * 5.6947 = 1.13895 N m, on Ixx = 0.0033 behind the rotor lag of eq 2
  // (tau = 0.017 s, on the torque for a small step), Omega'_f the gyro's derivative through the
  // 30 Hz second-order Butterworth (IMU_DGYRO_CUTOFF). Broken at the torque, the rate loop is
  // L(jw) = (P + I/s + D s H(s)) G(s) with G(s) = scale / (Ixx s (1 + tau s)) and H the filter;
  // its crossover, found below on a grid, is 69.1 rad/s (11 Hz) with 74.6 deg of phase margin (P
  // alone: 41.9 rad/s, 54.5 deg). Closed, the rate loop's 10-90 % rise is 0.0659 s (4.3 %
  // overshoot): twice as fast as PX4's autotune default target (MC_AT_RISE_TIME 0.14 s, range
  // 0.01-0.5 s), since the torque scale is the vehicle's full authority.
  const double scale = 0.2 * core::RotorCurve{}.thrust_N(core::RotorCurve{}.max_speed_rpm), ixx = 0.0033,
               lag_s = 0.017, kp = 0.15, ki = 0.2, kd = 0.003, wc = 2.0 * std::numbers::pi * 30.0;
  double crossover = 0.0, margin_deg = 0.0;
  for (double w = 1.0; w < 500.0; w += 0.01) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> h = wc * wc / (s * s + std::sqrt(2.0) * wc * s + wc * wc);
    const std::complex<double> l = (kp + ki / s + kd * s * h) * scale / (ixx * s * (1.0 + lag_s * s));
    if (std::abs(l) < 1.0) {
      crossover = w;
      margin_deg = 180.0 + std::arg(l) * 180.0 / std::numbers::pi;
      break;
    }
  }
  EXPECT_NEAR(crossover, 69.1, 0.05);
  EXPECT_NEAR(margin_deg, 74.6, 0.05);

  // The roll cascade as the linear model above, integrated (Euler, 1e-5 s): a unit rate step
  // (rate_sp held) and a 0.05 rad attitude step (rate_sp = 6.5 e, within the rate limit).
  const double roll_d = 0.05;
  auto simulate = [&](bool attitude_step) {
    double phi = 0.0, w = 0.0, torque = 0.0, integral = 0.0, wf = 0.0, wf_dot = 0.0, t = 0.0, t10 = -1.0, t90 = -1.0,
           peak = 0.0;
    const double dt = 1e-5, target = attitude_step ? roll_d : 1.0;
    for (int k = 0; k < 100000; ++k) {
      const double rate_sp = attitude_step ? 6.5 * (roll_d - phi) : 1.0;
      const double command = scale * (kp * (rate_sp - w) + integral - kd * wf_dot);
      integral += dt * ki * (rate_sp - w);
      const double wf_ddot = wc * wc * (w - wf) - std::sqrt(2.0) * wc * wf_dot;
      wf += dt * wf_dot;
      wf_dot += dt * wf_ddot;
      torque += dt * (command - torque) / lag_s;
      w += dt * torque / ixx;
      phi += dt * w;
      t += dt;
      const double y = (attitude_step ? phi : w) / target;
      if (t10 < 0.0 && y >= 0.1) t10 = t;
      if (t90 < 0.0 && y >= 0.9) t90 = t;
      peak = std::max(peak, y);
    }
    return std::pair{t90 - t10, peak};
  };
  const auto [rate_rise_s, rate_peak] = simulate(false);
  EXPECT_NEAR(rate_rise_s, 0.0659, 0.0005);
  EXPECT_NEAR(rate_peak, 1.043, 0.001);
  const auto [model_rise_s, model_peak] = simulate(true);

  EXPECT_NEAR(model_rise_s, 0.2374, 0.0005);  // and no overshoot: model_peak 0.9958

  const AttitudeStep flown = fly_roll_step("pid", roll_d, 1.0);
  ASSERT_GT(flown.rise_s, 0.0);
  std::printf("pid roll step: rise %.4f s (model %.4f s), peak %.4f (model %.4f)\n", flown.rise_s, model_rise_s,
              flown.peak, model_peak);
  // Tolerance as for se3: the 1 ms trace sampling and the 2 ms on-board hold, 5 ms.
  EXPECT_NEAR(flown.rise_s, model_rise_s, 0.005);
  EXPECT_NEAR(flown.peak, model_peak, 0.01);
}

TEST(BaselineFlight, PidIntegralRemovesAConstantWindErrorThatPAloneKeeps) {
  // Hover in a constant 4 m/s wind along -X: drag k w^2 = 0.017 * 16 = 0.272 N, a_w = 0.4973 m/s^2.
  // Without the integral, PX4's cascade holds a_w = K_vp K_p e: e = 0.4973 / (1.8 * 0.95) =
  // 0.2908 m downwind (PX4's thrust mapping is exact in steady state: m a_x of horizontal force).
  // With MPC_XY_VEL_I_ACC = 0.4 the integral removes it (slowly: the slow root of the cascade).
  Scenario s = scenario_file(std::string(QUADFAULT_TEST_DATA_DIR) + "/scenarios/baselines/constant_wind.yaml");
  const plant::FlightModel config = make_flight_model(s);
  core::GainSet p_only = core::default_gains("pid");
  p_only.set("mpc_xy_vel_i_acc", 0.0);
  const plant::FlightResult with_i = fly_named(config, "pid");
  const plant::FlightResult without_i = fly_named(make_flight_model(s), "pid", p_only);
  ASSERT_EQ(with_i.outcome, plant::FlightOutcome::completed) << with_i.message;
  ASSERT_EQ(without_i.outcome, plant::FlightOutcome::completed) << without_i.message;
  auto mean_x_over = [](const plant::FlightResult& r, double from_s, double to_s) {
    double sum = 0.0;
    int n = 0;
    for (const plant::TraceSample& t : r.trace)
      if (t.t_s >= from_s && t.t_s <= to_s) sum += t.pos_W_m.x(), ++n;
    return sum / n;
  };
  const double p_only_error = mean_x_over(without_i, 20.0, 30.0);
  const double pid_error_early = mean_x_over(with_i, 3.0, 4.0);
  const double pid_error_late = mean_x_over(with_i, 20.0, 30.0);
  std::printf("pid in wind: P only %.4f m, PID after 1-2 s %.4f m, after 18-28 s %.5f m\n", p_only_error,
              pid_error_early, pid_error_late);
  EXPECT_NEAR(p_only_error, -0.2908, 0.01);
  EXPECT_LT(std::abs(pid_error_late), 0.01);
  EXPECT_GT(std::abs(pid_error_early), 0.05);  // slowly: still off a second after the gust
}

TEST(BaselineFlight, PidHoldsItsPositionWithAPayloadInAConstantWind) {
  // The wind of the test above plus 200 g from 2 s: the vertical demand a_z = g (0.747 / 0.547 - 1)
  // = 3.59 m/s^2 makes the thrust produce a_xy (a_z + g) / g, more than the a_xy = 0.364 m/s^2 that
  // holds the drag, with no limit active. PX4 runs the tracking anti-windup only when the thrust
  // falls short (PR #19962), so the integral removes the error as in wind alone. Run on every step,
  // its correction would balance the integrand at e_v = -(2 / 1.8)(3.59 / 9.81) 0.364 = -0.148 m/s,
  // 0.148 / 0.95 = 0.156 m off (0.1557 m flown before the fix). Measured from 50 s: 7 um at most.
  Scenario s = scenario_file(std::string(QUADFAULT_TEST_DATA_DIR) + "/scenarios/baselines/payload_in_wind.yaml");
  const plant::FlightResult r = fly_named(make_flight_model(s), "pid");
  ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  double worst_m = 0.0;
  for (const plant::TraceSample& t : r.trace)
    if (t.t_s >= 50.0) worst_m = std::max(worst_m, std::abs(t.pos_W_m.x()));
  EXPECT_LT(worst_m, 0.001);
}

TEST(BaselineFlight, EveryRegisteredControllerFliesAHeadingAndTheSameHeadingPlus4PiAlike) {
  // A reference heading is any finite angle: 0.2 rad and 0.2 + 4 pi are the same heading, so a law
  // must fly them alike. (The paper's yaw error of eq 23 once wrapped by one 2 pi shift only, and a
  // heading of 10 rad turned the vehicle for the whole flight and climbed it 245 m.) Hover, then a
  // 1 m climb with the heading, 5 s on the reference plant (0.2 rad: indi flips on a heading step
  // of 0.3 rad or more, its clamped increments saturating on yaw); the two headings' sines and cosines
  // differ in their last bits, so the final positions agree to 1e-9 m, not bit for bit (measured:
  // at most 1.3e-15 m apart; before the fix dob and bs ended metres apart).
  for (const std::string& name : core::controller_names()) {
    SCOPED_TRACE(name);
    core::Vec3 final_m[2];
    for (int k = 0; k < 2; ++k) {
      plant::FlightModel config = hover_config(plant::PlantKind::reference, 5.0);
      const double yaw_rad = 0.2 + (k == 0 ? 0.0 : 4.0 * std::numbers::pi);
      config.reference = std::make_shared<core::StepReference>(config.initial.pos_W_m,
                                                               config.initial.pos_W_m + core::Vec3(0.0, 0.0, 1.0), 0.5, yaw_rad);
      const plant::FlightResult r = fly_named(config, name);
      ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
      final_m[k] = r.trace.back().pos_W_m;
      EXPECT_NEAR(r.trace.back().euler_rad.z(), 0.2, 0.01);
    }
    EXPECT_LT((final_m[0] - final_m[1]).norm(), 1e-9) << final_m[0].transpose() << " vs " << final_m[1].transpose();
  }
}

TEST(BaselineFlight, IndiFlipsOnAHeadingStepOfThreeTenthsOfARadian) {
  // README's limit of the indi baseline: the yaw demand of (19) at k_R = 544 per rad needs
  // 544 * 0.3 / (4 * 1.25 * 1.2e-6 * 2784.75^0.25 / 0.0058) = +-21,700 RPM on each rotor at 0.3 rad
  // (G's yaw entries, the slope of eq 35's drag torque over Izz: 1.88e-3 rad/s^2 per RPM; it is the
  // only yaw authority), and eq 11's increment, clamped rotor by rotor to 1..8000 RPM about the
  // 2785 RPM of hover, then tips the vehicle over; at 0.2 rad it still flies. Hover, a heading step
  // at t = 0.
  for (const double yaw_rad : {0.2, 0.3}) {
    SCOPED_TRACE(yaw_rad);
    plant::FlightModel config = hover_config(plant::PlantKind::reference, 3.0);
    config.reference = std::make_shared<core::StepReference>(config.initial.pos_W_m, config.initial.pos_W_m, 0.0, yaw_rad);
    const plant::FlightResult r = fly_named(config, "indi");
    EXPECT_EQ(r.outcome, yaw_rad < 0.25 ? plant::FlightOutcome::completed : plant::FlightOutcome::diverged) << r.message;
  }
}

TEST(BaselineFlight, EveryRegisteredControllerFliesEveryCatalogStudyInBothPlants) {
  // Every law of the registry (a new one in core/src/controllers/ included) completes each paper
  // study. The reference plant has no ground: a study that starts on the ground starts there
  // hovering at the reference's start instead.
  const std::vector<Scenario> catalog = load_catalog(QUADFAULT_CATALOG_DIR);
  ASSERT_EQ(catalog.size(), testing::kPaperStudies);
  for (const Scenario& s : catalog)
    for (const plant::PlantKind kind : {plant::PlantKind::bullet, plant::PlantKind::reference})
      for (const std::string& name : core::controller_names()) {
        SCOPED_TRACE(s.name + " " + name + " " + std::string(plant::to_string(kind)));
        plant::FlightModel config = make_flight_model(s);
        config.plant = kind;
        if (kind == plant::PlantKind::reference && config.initial.on_ground) {
          config.initial.on_ground = false;
          config.initial.pos_W_m = config.reference->at(0.0).pos_W_m;
        }
        const plant::FlightResult r = fly_named(config, name);
        ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
        EXPECT_NEAR(r.end_time_s, s.duration_s, 0.02);
      }
}

/// RMS over [from_s, to_s] of the tilt error: measured roll and pitch against the received command.
double rms_tilt_error_rad(const plant::FlightResult& r, double from_s, double to_s) {
  double sum = 0.0;
  int n = 0;
  for (const plant::TraceSample& t : r.trace) {
    if (t.t_s < from_s || t.t_s > to_s) continue;
    const double er = t.euler_rad.x() - t.command.roll_rad, ep = t.euler_rad.y() - t.command.pitch_rad;
    sum += er * er + ep * ep;
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(BaselineFlight, IndiRejectsAMomentDisturbanceThatSe3OnlySeesAsError) {
  // Same flight, same outer loop: rotor 0 (+X) -20 % and a 100 g payload at (5, 5) cm from 2 s.
  // Lee's PD attitude loop (eq 16) settles where the commanded torque k_R J e_R balances the moment
  // (J nominal: k_R J = 544 * 0.0033 = 1.795 N m/rad). Weight 0.647 kg * 9.81 = 6.347 N; the centre of
  // mass moves 0.1 * 0.05 / 0.647 = 7.73 mm along X and Y. Roll: tau_x = 7.73e-3 * 6.347 = 0.0491 N m,
  // e = 0.0273 rad. Pitch: with rotor 1 at 80 % the commanded thrust is about 6.347 / 0.95 = 6.68 N and
  // 0.9 tau_y = -(0.05 L T + c_x W) = -(0.0668 + 0.0491): tau_y = -0.1288 N m, e = 0.0717 rad. Tilt
  // error sqrt(0.0273^2 + 0.0717^2) = 0.077 rad (measured 0.080: the yaw error, also left by the PD,
  // is not in this estimate). INDI measures the moment in the filtered angular acceleration and
  // cancels it with the next increment.
  const Scenario s = scenario_file(std::string(QUADFAULT_TEST_DATA_DIR) + "/scenarios/baselines/moment_disturbance.yaml");
  const plant::FlightResult se3 = fly_named(make_flight_model(s), "se3");
  const plant::FlightResult indi = fly_named(make_flight_model(s), "indi");
  ASSERT_EQ(se3.outcome, plant::FlightOutcome::completed) << se3.message;
  ASSERT_EQ(indi.outcome, plant::FlightOutcome::completed) << indi.message;
  const double e_se3 = rms_tilt_error_rad(se3, 2.0, 8.0), e_indi = rms_tilt_error_rad(indi, 2.0, 8.0);
  const double e_se3_steady = rms_tilt_error_rad(se3, 5.0, 8.0), e_indi_steady = rms_tilt_error_rad(indi, 5.0, 8.0);
  std::printf("moment disturbance, RMS tilt error: se3 %.5f rad (steady %.5f), indi %.5f rad (steady %.5f)\n", e_se3,
              e_se3_steady, e_indi, e_indi_steady);
  EXPECT_LT(e_indi, 0.5 * e_se3);
  EXPECT_NEAR(e_se3_steady, 0.077, 0.008);
  EXPECT_LT(e_indi_steady, 0.1 * e_se3_steady);
}

}  // namespace
}  // namespace quadfault::faults
