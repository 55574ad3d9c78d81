// The disturbance observer (eq 19, 22) and the paper's BS-vs-DOB claim on a simple closed loop:
// the point mass of point_mass_loop.hpp, independent of the controller's nominal model.
#include <gtest/gtest.h>

#include <cmath>

#include "point_mass_loop.hpp"
#include "quadfault/core/backstepping_position.hpp"
#include "quadfault/core/controller_registry.hpp"

namespace qc = quadfault::core;
using qc::testing::LoopSample;
using qc::testing::PointMassLoop;

namespace {

qc::VehicleParams drag_free() {
  qc::VehicleParams v;
  v.drag_coeff_kgpm.setZero();
  return v;
}

PointMassLoop constant_disturbance(const qc::Vec3& w, double from_s = 0.0, double until_s = 1e9) {
  PointMassLoop loop;
  loop.vehicle = drag_free();
  loop.disturbance = [=](double t) { return (t >= from_s && t < until_s) ? w : qc::Vec3::Zero(); };
  return loop;
}

qc::BacksteppingParams dob_with_bandwidth(double lambda) {
  qc::BacksteppingParams p;
  p.observer_bandwidth_radps = lambda;
  return p;
}

double mean_abs_error_z(const std::vector<LoopSample>& s, double from_s, double target_m) {
  double sum = 0.0;
  int n = 0;
  for (const auto& x : s)
    if (x.t_s >= from_s) {
      sum += std::abs(x.pos_W_m.z() - target_m);
      ++n;
    }
  return sum / n;
}

}  // namespace

class ObserverBandwidth : public ::testing::TestWithParam<double> {};

TEST_P(ObserverBandwidth, EstimateIsFirstOrderLowPassOfTheDisturbance) {
  // Reading of eq 19: w~' = lambda (w - w~), so for a constant w from t = 0, w~(t) = w (1 - e^{-lambda t}).
  // The discrete observer at dt = 0.02 s is exactly w (1 - (1 - lambda dt)^k) (hover, level, no drag:
  // the loop's thrust acceleration is exactly the applied one); checked to 1e-9. That differs from the
  // continuous law by at most about (lambda dt / 2) e^-1 |w| = 0.0074 |w| at lambda = 2: the series
  // tolerance is 0.02 |w|, the one-time-constant check 0.01.
  const double lambda = GetParam();
  const qc::Vec3 w(0.0, 0.0, -1.5);
  const PointMassLoop loop = constant_disturbance(w);
  qc::BacksteppingPositionController ctl("dob", loop.vehicle, dob_with_bandwidth(lambda));
  const qc::StepReference hold(qc::Vec3(0, 0, 1), qc::Vec3(0, 0, 1), 0.0);
  const auto samples = loop.run(ctl, hold, 6.0 / lambda, qc::Vec3(0, 0, 1));
  for (const auto& s : samples) {
    const double k = std::round(s.t_s / 0.02);
    ASSERT_NEAR(s.estimate_W_mps2.z(), w.z() * (1.0 - std::pow(1.0 - lambda * 0.02, k)), 1e-9);
    ASSERT_NEAR(s.estimate_W_mps2.z(), w.z() * (1.0 - std::exp(-lambda * s.t_s)), 0.02 * std::abs(w.z()))
        << "t = " << s.t_s;
  }
  // One time constant: 63.2 % of w.
  const auto at_tau = samples[static_cast<std::size_t>(std::lround(1.0 / lambda / 0.02))];
  EXPECT_NEAR(at_tau.estimate_W_mps2.z() / w.z(), 1.0 - std::exp(-1.0), 0.01);
}

INSTANTIATE_TEST_SUITE_P(PaperAndFaster, ObserverBandwidth, ::testing::Values(0.5, 1.0, 2.0));

TEST(Observer, VelocityErrorFollowsEq30) {
  // Eq 30: z2' = -c2 z2 + w - w~. Check it by finite differences of z2 at a fine control step
  // (dt = 1 ms) during a 0.5 m climb with w = -1 m/s^2, away from the reference jump at t = 0.5 s.
  // The discrete law makes the x2 part exact; alpha1 adds an O(dt c1p |a|) error: about 0.01 m/s^2.
  // Tolerance 0.03 m/s^2.
  const qc::Vec3 w(0.0, 0.0, -1.0);
  PointMassLoop loop = constant_disturbance(w);
  loop.control_dt_s = 0.001;
  loop.substeps = 4;
  qc::BacksteppingPositionController ctl("dob", loop.vehicle, qc::BacksteppingParams{});
  const qc::StepReference climb(qc::Vec3(0, 0, 1), qc::Vec3(0, 0, 1.5), 0.5);
  qc::PositionMeasurement meas;
  meas.pos_W_m = qc::Vec3(0, 0, 1);
  ctl.reset(meas);
  // Re-run the loop by hand so that z2 is read after every step.
  qc::Vec3 pos = meas.pos_W_m, vel = qc::Vec3::Zero();
  qc::Vec3 prev_z2 = qc::Vec3::Zero(), prev_rhs = qc::Vec3::Zero();
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * 0.001;
    meas.pos_W_m = pos;
    meas.vel_W_mps = vel;
    qc::AttitudeCommand cmd;
    ASSERT_TRUE(ctl.step(meas, climb.at(t), 0.001, cmd));
    const qc::Vec3 z2 = ctl.last_velocity_error_W_mps();
    const bool around_jump = std::abs(t - 0.5) < 0.0025;
    if (k > 0 && !around_jump) worst = std::max(worst, ((z2 - prev_z2) / 0.001 - prev_rhs).norm());
    prev_rhs = -5.0 * z2 + w - ctl.disturbance_estimate_W_mps2();
    prev_z2 = z2;
    const qc::Vec3 acc(0, 0, cmd.thrust_N / loop.vehicle.mass_kg - loop.vehicle.gravity_mps2 + w.z());
    pos += 0.001 * vel + 0.5e-6 * acc;
    vel += 0.001 * acc;
  }
  EXPECT_LT(worst, 0.03);
}

TEST(Observer, SaturatesAtMwWithAntiWindup) {
  // w = -8 m/s^2 > Mw = 5 (eq 22) for 4 s, then 0. The estimate must stay within +-5 and sit at -5.
  // Anti-windup: when w vanishes, the estimate leaves the limit at once: one step later it is
  // -5 + lambda dt (0 - (-5)) = -4.9 (without anti-windup its hidden state would be at -8 and it
  // would stay clipped for ln(8/5)/lambda = 0.47 s), then decays as -5 e^{-(t - 4)}.
  const PointMassLoop loop = constant_disturbance(qc::Vec3(0, 0, -8.0), 0.0, 4.0);
  qc::BacksteppingPositionController ctl("dob", loop.vehicle, qc::BacksteppingParams{});
  const qc::StepReference hold(qc::Vec3(0, 0, 1), qc::Vec3(0, 0, 1), 0.0);
  const auto samples = loop.run(ctl, hold, 8.0, qc::Vec3(0, 0, 1));
  for (const auto& s : samples) ASSERT_LE(s.estimate_W_mps2.cwiseAbs().maxCoeff(), 5.0 + 1e-12);
  EXPECT_DOUBLE_EQ(samples[199].estimate_W_mps2.z(), -5.0);  // t = 3.98 s
  EXPECT_NEAR(samples[201].estimate_W_mps2.z(), -4.9, 1e-6);  // t = 4.02 s
  EXPECT_NEAR(samples[250].estimate_W_mps2.z(), -5.0 * std::pow(0.98, 50), 1e-6);  // t = 5 s
}

TEST(PaperClaim, PlainBacksteppingLeavesSteadyStateErrorTheObserverRemoves) {
  // 1 m climb at t = 1 s, then a constant w = -2 m/s^2 from t = 5 s (a payload-like deficit).
  // Plain BS (eq 21 with w~ = 0): z2 -> w/c2 = -0.4 m/s, and z1 obeys
  // z1'' + c1p z1' + c1i z1 = z2', whose slow root for c1i = 0.05 is -1 + sqrt(1 - 0.05) = -0.0253/s
  // (tau = 39.5 s): z1 jumps to about w/(c1p c2) = -0.2 m and 8-10 s later is still about
  // -0.2 e^{-0.0253 t} ~ -0.16 m: 16 % of the step (measured 15.1 %). The DOB cancels w with
  // tau = 1 s, but the same slow root keeps a tail for both controllers: the step itself
  // (I'' + c1p I' + c1i I = 0, I'(0) = -1) leaves z1 ~ (0.0253 / 1.95) e^{-0.0253 t} = 1.3 %, and the
  // observer's transient (int z2 = -w/(lambda c2) = 0.4 m s) another ~0.5 %: measured 1.73 %.
  // Bounds: BS > 10 %, DOB < 2 % (the paper's band) and below a fifth of BS.
  const PointMassLoop loop = constant_disturbance(qc::Vec3(0, 0, -2.0), 5.0);
  const qc::StepReference climb(qc::Vec3(0, 0, 1), qc::Vec3(0, 0, 2), 1.0);
  const qc::VehicleParams nominal = loop.vehicle;
  auto bs = qc::make_controller("bs", qc::default_gains("bs"), nominal);
  auto dob = qc::make_controller("dob", qc::default_gains("dob"), nominal);
  const double bs_sse = mean_abs_error_z(loop.run(*bs.position, climb, 15.0, qc::Vec3(0, 0, 1)), 13.0, 2.0);
  const double dob_sse = mean_abs_error_z(loop.run(*dob.position, climb, 15.0, qc::Vec3(0, 0, 1)), 13.0, 2.0);
  EXPECT_GT(bs_sse, 0.10);
  EXPECT_LT(dob_sse, 0.02);
  EXPECT_LT(dob_sse, 0.2 * bs_sse);
}

TEST(PaperClaim, SpeedControlLeavesWOverC2ForPlainBackstepping) {
  // Fig 8: 1 m/s along X from t = 1 s, then a constant w = -0.5 m/s^2 along X from t = 3 s (a
  // head wind). The X axis is speed-controlled (VelocityReference opens its position loop), so eq 30
  // holds alone: z2' = -c2 z2 + w - w~. Plain BS: z2 -> w / c2 = -0.1 m/s, a 10 % speed error
  // (the paper: 8 %). Exactly: eq 9 commands the pitch theta = m a_x / U1 = a_x cos(theta) / g and
  // the point mass flies g tan(theta), so the balance g tan(theta) = |w| leaves -c2 z2 = g theta /
  // cos(theta), z2 = -0.1000432 m/s; measured equal to 1e-10, tolerance 1e-8 m/s. DOB: the 50 Hz
  // observer leaves w - w~ = w 0.98^k, k control steps after the onset, i.e. w e^(-l t) with
  // l = -ln(0.98) / 0.02 = 1.0101/s, so z2 = w (e^(-l t) - e^(-c2 t)) / (c2 - l); its mean over the
  // window [8, 10] s (5-7 s after the onset) is w (e^(-5 l) - e^(-7 l)) / (2 l (c2 - l)) =
  // -3.446e-4 m/s. Measured -3.455e-4 m/s (the 50 Hz hold and the window's 100 samples shift it by
  // about 1 %); tolerance 1e-5 m/s (3 %).
  const PointMassLoop loop = constant_disturbance(qc::Vec3(-0.5, 0, 0), 3.0);
  const qc::VelocityReference cruise(qc::Vec3(0, 0, 1), qc::Vec3(1, 0, 0), 1.0);
  EXPECT_EQ(cruise.at(0.0).position_loop, qc::Vec3(0, 1, 1));
  const auto speed_error = [&](const std::string& name) {
    auto ctl = qc::make_controller(name, qc::default_gains(name), loop.vehicle);
    double sum = 0.0;
    int n = 0;
    for (const auto& s : loop.run(*ctl.position, cruise, 10.0, qc::Vec3(0, 0, 1)))
      if (s.t_s >= 8.0) {
        sum += s.vel_W_mps.x() - 1.0;
        ++n;
      }
    return sum / n;
  };
  const double g = 9.81, c2 = 5.0, w = -0.5;
  const double theta = std::atan(-w / g);
  EXPECT_NEAR(speed_error("bs"), -g * theta / (c2 * std::cos(theta)), 1e-8);
  const double l = -std::log(0.98) / 0.02;
  EXPECT_NEAR(speed_error("dob"), w * (std::exp(-5.0 * l) - std::exp(-7.0 * l)) / (2.0 * l * (c2 - l)), 1e-5);
}
