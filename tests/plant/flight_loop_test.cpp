// The closed loop around the plant: link timing, outcomes, determinism, plant agreement, eq 18.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "fake_controllers.hpp"
#include "flight_helpers.hpp"
#include "thrown.hpp"
#include "quadfault/plant/plant_state.hpp"
#include "quadfault/plant/rotor_model.hpp"
#include "quadfault/plant/trace_csv.hpp"

namespace quadfault::plant {
namespace {

using testing::ClockPositionController;
using testing::fly_with;
using testing::RecordingAttitudeController;
using testing::step_flight;

/// An extra delay of s, stated as at most stated_max_s (a fault that states less than it does).
class ConstantExtraDelay final : public LinkPerturbation {
 public:
  explicit ConstantExtraDelay(double s, double stated_max_s) : s_(s), stated_max_s_(stated_max_s) {}
  double extra_delay_s(double, std::mt19937_64&) noexcept override { return s_; }
  double max_extra_delay_s() const noexcept override { return stated_max_s_; }

 private:
  double s_, stated_max_s_;
};

class LoseEveryThird final : public LinkPerturbation {
 public:
  double extra_delay_s(double, std::mt19937_64&) noexcept override { return 0.0; }
  bool lost(double, std::mt19937_64&) noexcept override { return (n_++ % 3) == 1; }

 private:
  int n_ = 0;
};

/// A payload attached at t_on_s (a stand-in for the fault library's payload step).
class PayloadFrom final : public VehiclePerturbation {
 public:
  PayloadFrom(double mass_kg, double t_on_s) : mass_kg_(mass_kg), t_on_s_(t_on_s) {}
  void apply(const PerturbationContext& ctx, std::mt19937_64&, VehicleCondition& c) noexcept override {
    if (ctx.t_s >= t_on_s_) c.attach(AttachedMass{mass_kg_, core::Vec3::Zero()});
  }

 private:
  double mass_kg_, t_on_s_;
};

/// A wind that is not a number from t_on_s on (a perturbation gone wrong): the state goes non-finite.
class NanWindFrom final : public VehiclePerturbation {
 public:
  explicit NanWindFrom(double t_on_s) : t_on_s_(t_on_s) {}
  void apply(const PerturbationContext& ctx, std::mt19937_64&, VehicleCondition& c) noexcept override {
    if (ctx.t_s >= t_on_s_) c.wind_W_mps.x() = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  double t_on_s_;
};

/// Gusts: wind drawn from the vehicle stream every step (tests that the stream is seeded).
class RandomGust final : public VehiclePerturbation {
 public:
  void apply(const PerturbationContext&, std::mt19937_64& rng, VehicleCondition& c) noexcept override {
    c.wind_W_mps.x() += gust_(rng);
  }

 private:
  std::normal_distribution<double> gust_{0.0, 0.5};
};

FlightModel hover_config(double duration_s) {
  FlightModel config = step_flight(core::Vec3::Zero(), duration_s);
  config.trace_decimation = 1;
  return config;
}

core::Vec4 trim_rpm(const FlightModel& c) {
  return core::Vec4::Constant(c.rotor.hover_speed_rpm(c.vehicle.mass_kg, c.vehicle.gravity_mps2));
}

/// The send time the vehicle should hold at attitude call n: the newest packet with
/// send + delay <= t (packets every 20 ms), tagged send + 1; before the first arrival the initial
/// hover command (tag 0).
double expected_tag(int call, double delay_s) {
  const double t = call * 0.002;
  if (t + 1e-9 < delay_s) return 0.0;
  return std::floor((t - delay_s + 1e-9) / 0.02) * 0.02 + 1.0;
}

TEST(FlightLoop, LinkDelaysCommandsByExactlyTheConfiguredTime) {
  for (double extra_s : {0.0, 0.013}) {
    FlightModel config = hover_config(1.0);
    if (extra_s > 0.0) config.link_faults.push_back([extra_s] { return std::make_unique<ConstantExtraDelay>(extra_s, extra_s); });
    ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2);
    RecordingAttitudeController attitude(trim_rpm(config));
    const FlightResult r = fly(config, position, attitude);
    ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
    ASSERT_EQ(attitude.calls(), 501);  // t = 0, 0.002, ..., 1.0 at 500 Hz
    const double delay_s = config.rates.link_delay_s + extra_s;
    for (int n = 0; n < attitude.calls(); ++n)
      ASSERT_NEAR(attitude.tag(n), expected_tag(n, delay_s), 1e-12) << "call " << n << " delay " << delay_s;
    // The trace records the command the vehicle holds: the packet sent at 0.5 s arrives at 0.54 s.
    EXPECT_NEAR(r.trace[540].command.roll_rad, 1.5 + (extra_s > 0.0 ? -0.02 : 0.0), 1e-12);
  }
}

/// Records the send time of every packet the flight asks it about.
class SendTimeRecorder final : public LinkPerturbation {
 public:
  explicit SendTimeRecorder(std::vector<double>& sends_s) : sends_s_(sends_s) {}
  double extra_delay_s(double send_time_s, std::mt19937_64&) noexcept override {
    sends_s_.push_back(send_time_s);
    return 0.0;
  }

 private:
  std::vector<double>& sends_s_;
};

// LoopRates::ticks_within (what the scenario reader checks a fault's window against) agrees with
// the ticks the flight loop runs: the packets it sends at position_hz 40 (every 25 physics steps
// at 1 kHz), each window [a, b) tried just around every send time and between two of them.
TEST(FlightLoop, TicksWithinAreThePacketsTheLoopSends) {
  FlightModel config = hover_config(1.0);
  config.rates.position_hz = 40.0;
  std::vector<double> sends_s;
  config.link_faults.push_back([&sends_s] { return std::make_unique<SendTimeRecorder>(sends_s); });
  ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2);
  RecordingAttitudeController attitude(trim_rpm(config));
  ASSERT_EQ(fly(config, position, attitude).outcome, FlightOutcome::completed);
  ASSERT_EQ(sends_s.size(), 41u);  // t = 0, 0.025, ..., 1.0
  const auto sent_within = [&](double a, double b) {
    return std::any_of(sends_s.begin(), sends_s.end(), [&](double t) { return a <= t && t < b; });
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < sends_s.size(); ++j) {
    const double t = sends_s[j], next = sends_s[j + 1];
    for (const auto& [a, b] : {std::pair{t, std::nextafter(t, inf)}, std::pair{std::nextafter(t, inf), next},
                               std::pair{std::nextafter(t, -inf), t}, std::pair{0.5 * (t + next), std::nextafter(next, inf)}})
      EXPECT_EQ(config.rates.ticks_within(config.rates.position_hz, a, b), sent_within(a, b))
          << "window [" << a << ", " << b << ") around the packet at " << t << " s";
  }
}

// A pure delay delivers every packet, however many are in flight: 1 s at 500 Hz is 500 packets,
// where a ring of 64 packets dropped 87 % of them without a word (s12 hunt3 2). The vehicle holds,
// at attitude call n (t = n 2 ms), the newest packet sent at or before t - 1 s, tagged send + 1.
TEST(FlightLoop, ALongDelayDeliversEveryPacket) {
  FlightModel config = hover_config(2.0);
  config.rates.link_delay_s = 1.0;
  config.rates.position_hz = 500.0;
  ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2);
  RecordingAttitudeController attitude(trim_rpm(config));
  const FlightResult r = fly(config, position, attitude);
  ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
  EXPECT_EQ(r.message, "");
  ASSERT_EQ(attitude.calls(), 1001);
  for (int n = 0; n < attitude.calls(); ++n) {
    const double t_s = n * 0.002;
    const double expected = t_s + 1e-9 < 1.0 ? 0.0 : std::floor((t_s - 1.0 + 1e-9) / 0.002) * 0.002 + 1.0;
    ASSERT_NEAR(attitude.tag(n), expected, 1e-9) << "call " << n;
  }
}

// A link fault that delays more than its max_extra_delay_s can fill the buffer: the packets dropped
// for room are counted in the flight's message, never silent. Stated 0 s, it delays 0.5 s: the
// buffer holds the 4 packets of the nominal 0.04 s at 50 Hz, and about 0.5 s / 20 ms = 25 are in
// flight at once, so most packets are dropped.
TEST(FlightLoop, PacketsDroppedForRoomAreNamedInTheMessage) {
  FlightModel config = hover_config(1.0);
  config.link_faults.push_back([] { return std::make_unique<ConstantExtraDelay>(0.5, 0.0); });
  ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2);
  RecordingAttitudeController attitude(trim_rpm(config));
  const FlightResult r = fly(config, position, attitude);
  EXPECT_EQ(r.outcome, FlightOutcome::completed);
  EXPECT_NE(r.message.find("packets dropped: more in flight than the link's buffer of 4"), std::string::npos) << r.message;
}

TEST(FlightLoop, LostPacketsLeaveTheOlderCommand) {
  FlightModel config = hover_config(0.2);
  config.link_faults.push_back([] { return std::make_unique<LoseEveryThird>(); });
  ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2);
  RecordingAttitudeController attitude(trim_rpm(config));
  ASSERT_EQ(fly(config, position, attitude).outcome, FlightOutcome::completed);
  // Packets 1, 4, 7 ... (sent at 0.02, 0.08, ...) are lost: at t = 0.065 s (call 32.5 -> 33 at
  // 0.066) the vehicle still holds the packet sent at 0.00, not the one sent at 0.02.
  EXPECT_NEAR(attitude.tag(33), 1.00, 1e-12);
  EXPECT_NEAR(attitude.tag(40), 1.04, 1e-12);  // t = 0.08: the packet sent at 0.04 arrived
}

/// Reports success with a NaN speed on rotor 1 from t = 0.1 s on.
class NanRotorAttitude final : public core::AttitudeController {
 public:
  explicit NanRotorAttitude(const core::Vec4& speed_rpm) : speed_rpm_(speed_rpm) {}
  std::string_view name() const noexcept override { return "nan-rotor"; }
  void reset() noexcept override { t_s_ = 0.0; }
  bool step(const core::AttitudeMeasurement&, const core::AttitudeCommand&, double dt_s,
            core::RotorSpeedCommand& out) noexcept override {
    out.speed_rpm = speed_rpm_;
    if (t_s_ >= 0.1 - 1e-9) out.speed_rpm[1] = std::numeric_limits<double>::quiet_NaN();
    t_s_ += dt_s;
    return true;
  }

 private:
  core::Vec4 speed_rpm_;
  double t_s_ = 0.0;
};

// A controller that "succeeds" with a NaN rotor speed has failed, in both plants alike: Bullet
// ended such a flight diverged, the reference plant read the NaN as a stopped rotor and the flight
// crashed (s12 hunt3 3).
TEST(FlightLoop, ANanRotorSpeedIsTheControllersFailureInBothPlants) {
  for (const PlantKind kind : {PlantKind::bullet, PlantKind::reference}) {
    FlightModel config = hover_config(1.0);
    config.plant = kind;
    ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2);
    NanRotorAttitude attitude(trim_rpm(config));
    const FlightResult r = fly(config, position, attitude);
    EXPECT_EQ(r.outcome, FlightOutcome::controller_failed) << to_string(kind) << ": " << r.message;
    EXPECT_NEAR(r.end_time_s, 0.1, 1e-9) << to_string(kind);
    EXPECT_EQ(r.message, "attitude controller 'nan-rotor' returned a rotor speed that is not a number at t = 0.1 s")
        << to_string(kind);
  }
}

TEST(FlightLoop, ControllerFailureEndsTheFlightWithAReason) {
  FlightModel config = hover_config(2.0);
  ClockPositionController position(config.vehicle.mass_kg * config.vehicle.gravity_mps2, 0.5);
  RecordingAttitudeController attitude(trim_rpm(config));
  const FlightResult r = fly(config, position, attitude);
  EXPECT_EQ(r.outcome, FlightOutcome::controller_failed);
  EXPECT_NEAR(r.end_time_s, 0.5, 1e-9);
  EXPECT_NE(r.message.find("clock"), std::string::npos) << r.message;
  EXPECT_EQ(to_string(r.outcome), "controller_failed");
}

TEST(FlightLoop, RunawayIsADivergenceAndAFlipEndsInACrash) {
  // Full throttle: 22.8 N against 5.37 N of weight, 31.9 m/s^2 up; drag caps the climb at
  // sqrt(17.4 / 0.017) = 32 m/s, so the speed limit is lowered to 20 m/s to count it as runaway
  // (reached after ~0.8 s: 20 m/s at ~25 m/s^2 mean, with the rotor lag).
  FlightModel config = hover_config(10.0);
  config.divergence.max_speed_mps = 20.0;
  ClockPositionController position(5.0);
  RecordingAttitudeController full_throttle(core::Vec4::Constant(8000.0));
  const FlightResult up = fly(config, position, full_throttle);
  EXPECT_EQ(up.outcome, FlightOutcome::diverged);
  EXPECT_NE(up.message.find("max_speed_mps"), std::string::npos) << up.message;
  EXPECT_LT(up.end_time_s, 1.5);
  EXPECT_GT(up.end_time_s, 0.6);

  // A flip over the ground is let fall: the flight ends at the impact it leads to (crashed).
  RecordingAttitudeController one_rotor(core::Vec4(8000.0, 1.0, 1.0, 1.0));
  const FlightResult flip = fly(config, position, one_rotor);
  EXPECT_EQ(flip.outcome, FlightOutcome::crashed);
  EXPECT_NE(flip.message.find("after a flip"), std::string::npos) << flip.message;
  // A state that goes non-finite (here through a NaN wind from t = 0.5 s) is a divergence, in both
  // plants; NaN rotor speeds are the controller's failure instead
  // (ANanRotorSpeedIsTheControllersFailureInBothPlants).
  for (const PlantKind kind : {PlantKind::bullet, PlantKind::reference}) {
    FlightModel windy = hover_config(2.0);
    windy.plant = kind;
    windy.vehicle_faults.push_back([] { return std::make_unique<NanWindFrom>(0.5); });
    RecordingAttitudeController hover(trim_rpm(windy));
    const FlightResult bad = fly(windy, position, hover);
    EXPECT_EQ(bad.outcome, FlightOutcome::diverged) << to_string(kind) << ": " << bad.message;
    EXPECT_NE(bad.message.find("non-finite"), std::string::npos) << to_string(kind) << ": " << bad.message;
  }
}

FlightModel noisy_gusty(std::uint64_t seed) {
  FlightModel config = step_flight(core::Vec3(1.0, 0.0, 0.5), 4.0);
  config.seed = seed;
  config.sensors.mocap_pos_noise_std_m = 1e-3;
  config.sensors.mocap_att_noise_std_rad = 2e-3;
  config.vehicle_faults.push_back([] { return std::make_unique<RandomGust>(); });
  return config;
}

std::string csv_of(const FlightResult& r) {
  std::ostringstream out;
  write_trace_csv(out, r);
  return out.str();
}

TEST(FlightLoop, IdenticalSeedsGiveByteIdenticalTraces) {
  const std::string a = csv_of(fly_with(noisy_gusty(42), "dob"));
  const std::string b = csv_of(fly_with(noisy_gusty(42), "dob"));
  const std::string c = csv_of(fly_with(noisy_gusty(43), "dob"));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(FlightLoop, OneModelFlownTwiceAndOnTwoThreadsAtOnceGivesOneTrace) {
  // The model holds factories, not perturbations: RandomGust keeps a normal distribution's cached
  // draw, and motion-capture noise and the link draw from the seeded streams; each flight makes its
  // own. A state kept in the model would make the second flight, or one of two concurrent flights,
  // differ.
  const FlightModel model = noisy_gusty(42);
  const std::string first = csv_of(fly_with(model, "dob"));
  const std::string second = csv_of(fly_with(model, "dob"));
  std::string on_thread[2];
  {
    std::thread a([&] { on_thread[0] = csv_of(fly_with(model, "dob")); });
    std::thread b([&] { on_thread[1] = csv_of(fly_with(model, "dob")); });
    a.join();
    b.join();
  }
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, on_thread[0]);
  EXPECT_EQ(first, on_thread[1]);
  EXPECT_GT(first.size(), 1000u);
}

TEST(FlightLoop, BulletAndReferenceAgreeOverAWholeClosedLoopFlight) {
  // The DOB controller flies a (1, 0, 0.5) m step for 10 s on each plant. The loop corrects
  // the integrators' differences instead of letting them grow, so the traces stay within a few
  // millimetres of each other even though the step saturates the tilt. Measured 6.37e-4 m and
  // 3.16e-3 rad; tolerance 1 mm and 5 mrad, as for every catalog flight (faults' PlantAgreement).
  FlightModel config = step_flight(core::Vec3(1.0, 0.0, 0.5), 10.0);
  const FlightResult bullet = fly_with(config, "dob");
  config.plant = PlantKind::reference;
  const FlightResult reference = fly_with(config, "dob");
  ASSERT_EQ(bullet.outcome, FlightOutcome::completed);
  ASSERT_EQ(reference.outcome, FlightOutcome::completed);
  ASSERT_EQ(bullet.trace.size(), reference.trace.size());
  double pos_W_m = 0.0, att_rad = 0.0;
  for (std::size_t i = 0; i < bullet.trace.size(); ++i) {
    pos_W_m = std::max(pos_W_m, (bullet.trace[i].pos_W_m - reference.trace[i].pos_W_m).norm());
    att_rad = std::max(att_rad, (bullet.trace[i].euler_rad - reference.trace[i].euler_rad).cwiseAbs().maxCoeff());
  }
  std::printf("closed loop 10 s: max |d pos| %.3e m, max |d euler| %.3e rad\n", pos_W_m, att_rad);
  EXPECT_LT(pos_W_m, 1e-3);
  EXPECT_LT(att_rad, 5e-3);
}

TEST(FlightLoop, TrueDisturbanceOfAPayloadAndTheObserverThatTracksIt) {
  // Hovering with 200 g more than the nominal model knows (Fig 7a): at equilibrium U1 = (m + 0.2) g,
  // so w_z = a - F0 - U1 / m = 0 + g - (m + 0.2) g / m = -0.2 g / m = -3.587 m/s^2 (eq 18), within
  // the observer's limit Mw = 5. The DOB estimate (1 rad/s low-pass of w) must track it: 11 s after
  // the payload it lags w by 3.587 0.98^550 = 5.4e-5 m/s^2 (50 Hz). Measured at 12 s: w_true 4.7e-6
  // and w_est 8.3e-5 m/s^2 from -0.2 g / m; tolerances 1e-5 and 2e-4 m/s^2.
  FlightModel config = step_flight(core::Vec3::Zero(), 12.0);
  config.vehicle_faults.push_back([] { return std::make_unique<PayloadFrom>(0.2, 1.0); });
  const FlightResult r = fly_with(config, "dob");
  ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
  const TraceSample& last = r.trace.back();
  const double w_z = -0.2 * config.vehicle.gravity_mps2 / config.vehicle.mass_kg;
  std::printf("payload: w_true %.4f, w_est %.4f (expected %.4f) m/s^2, z error %.4f m\n",
              last.dist_true_W_mps2.z(), last.dist_est_W_mps2.z(), w_z, last.pos_W_m.z() - 1.0);
  EXPECT_NEAR(last.dist_true_W_mps2.z(), w_z, 1e-5);
  EXPECT_NEAR(last.dist_est_W_mps2.z(), w_z, 2e-4);
  EXPECT_LT(std::abs(last.pos_W_m.z() - 1.0), 0.02);  // the paper's 2 % band (of a 1 m reference)
  // Before the payload, in hover, w = 0 (tolerance 1e-6 m/s^2: the loop holds trim exactly).
  EXPECT_LT(r.trace[90].dist_true_W_mps2.norm(), 1e-6);
}

TEST(FlightLoop, TakesOffFromTheGround) {
  // Remark 2: the flight starts on the ground (rotors idle, zero-thrust command) and climbs to the
  // reference; the observer's saturation keeps it from winding up while the ground holds it.
  FlightModel config;
  config.duration_s = 10.0;
  config.initial.on_ground = true;
  config.reference = std::make_shared<core::StepReference>(core::Vec3::Zero(), core::Vec3(0.0, 0.0, 1.0), 1.0);
  const FlightResult r = fly_with(config, "dob");
  ASSERT_EQ(r.outcome, FlightOutcome::completed) << r.message;
  EXPECT_NEAR(r.trace.front().pos_W_m.z(), kBodyHalfHeight_m, 1e-12);
  EXPECT_LT(std::abs(r.trace.back().pos_W_m.z() - 1.0), 0.05);
}

TEST(FlightLoop, InvalidConfigIsASetupErrorNamingTheField) {
  FlightModel config = hover_config(1.0);
  config.rates.attitude_hz = 300.0;  // does not divide 1000 Hz
  ClockPositionController position(5.0);
  RecordingAttitudeController attitude(trim_rpm(config));
  try {
    (void)fly(config, position, attitude);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("attitude_hz"), std::string::npos) << e.what();
  }
}

// A flight takes at most kMaxPhysicsSteps steps, and its trace at most kMaxTraceSamples samples
// (steps 0, D, 2D, ... up to the last: floor(steps / D) + 1), counted as the flight counts them.
TEST(FlightLoop, StepsAndTraceSamplesAreBounded) {
  FlightModel config = step_flight(core::Vec3::Zero(), 200.0);
  config.rates.physics_hz = 1e5;  // 2e7 steps, the most a flight may take
  config.trace_decimation = FlightModel::kDefaultTraceDecimation;
  EXPECT_NO_THROW(config.validate());  // 2e7 / 20 + 1 = 1,000,001 samples: the cap exactly
  config.trace_decimation = 19;        // 1,052,632 samples
  EXPECT_EQ(quadfault::testing::thrown_message<core::InvalidParameter>([&] { config.validate(); }),
            "FlightModel.trace_decimation = 19: records 1052632 trace samples over 20000000 physics steps, more than "
            "the 1000001 a trace may hold (224 MB); record a sample every 20 steps or more");
  config.trace_decimation = 20;
  config.duration_s = 200.00001;  // 20,000,001 steps
  EXPECT_EQ(quadfault::testing::thrown_message<core::InvalidParameter>([&] { config.validate(); }),
            "FlightModel.duration_s = 200.00001: is 20000001 physics steps at physics_hz 1e+05, more than the 20000000 "
            "a flight may take");
}

}  // namespace
}  // namespace quadfault::plant
