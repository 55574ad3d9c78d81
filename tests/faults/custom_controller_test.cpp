// The open controller API end to end: a law defined only in this file (a PD position loop and a PD
// attitude loop, not in core/) is registered at run time, listed, has its gains set by name and
// validated with the registry's messages, and flies a catalog scenario. The registry knows nothing
// of it beforehand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "flight_judge.hpp"
#include "thrown.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/mixer.hpp"
#include "quadfault/faults/scenario_parser.hpp"

namespace quadfault::faults {
namespace {
namespace testing_helpers = quadfault::testing;

/// The test law's gains, reflected through the field mechanism like any law in the tree.
struct PdGains {
  double kp_per_s2 = 9.0;       // position: a = kp e + kd e' (wn = 3 rad/s, zeta = 1)
  double kd_per_s = 6.0;
  double att_kp = 100.0;        // attitude: u_a = -att_kp (q - q_d) - att_kd q', mixer-scaled units
  double att_kd = 12.0;
  double max_tilt_rad = 0.4;
  template <class V>
  void visit(V& v) {
    v.number("kp_per_s2", kp_per_s2, core::Need::optional, {"1/s^2", core::Range::positive(), "position error to acceleration"});
    v.number("kd_per_s", kd_per_s, core::Need::optional, {"1/s", core::Range::positive(), "velocity error to acceleration"});
    v.number("att_kp", att_kp, core::Need::optional, {"scaled input per rad", core::Range::positive(), "attitude error gain"});
    v.number("att_kd", att_kd, core::Need::optional, {"scaled input per rad/s", core::Range::positive(), "rate damping"});
    v.number("max_tilt_rad", max_tilt_rad, core::Need::optional, {"rad", core::Range::closed(0.05, 1.0), "tilt limit"});
  }
  /// A rule across fields: the PD loop must not be underdamped by more than zeta = 0.5 (kd^2 >= kp).
  void validate() const {
    if (!(kd_per_s * kd_per_s >= kp_per_s2)) core::fail_parameter("PdGains", "kd_per_s", kd_per_s, "must be >= sqrt(kp_per_s2)");
  }
};

class PdPosition final : public core::PositionController {
 public:
  PdPosition(const PdGains& g, const core::VehicleParams& v) : g_(g), mass_kg_(v.mass_kg), gravity_mps2_(v.gravity_mps2) {}
  std::string_view name() const noexcept override { return "test-pd"; }
  void reset(const core::PositionMeasurement&) noexcept override {}
  bool step(const core::PositionMeasurement& m, const core::Reference& r, double dt_s,
            core::AttitudeCommand& cmd) noexcept override {
    if (!(dt_s > 0.0) || !m.pos_W_m.allFinite() || !m.vel_W_mps.allFinite() || !r.pos_W_m.allFinite()) return false;
    core::Vec3 a = g_.kp_per_s2 * (r.pos_W_m - m.pos_W_m) + g_.kd_per_s * (r.vel_W_mps - m.vel_W_mps) + r.acc_W_mps2;
    a.z() += gravity_mps2_;
    const double c = std::cos(r.yaw_rad), s = std::sin(r.yaw_rad);
    // Z-Y-X Euler angles whose thrust axis points along a (small-angle form of eq 11's inverse).
    const double pitch_rad = std::clamp(std::atan2(a.x() * c + a.y() * s, a.z()), -g_.max_tilt_rad, g_.max_tilt_rad);
    const double roll_rad = std::clamp(std::atan2(a.x() * s - a.y() * c, a.z()), -g_.max_tilt_rad, g_.max_tilt_rad);
    cmd = core::AttitudeCommand::from_euler(core::Vec3(roll_rad, pitch_rad, r.yaw_rad),
                                            std::max(0.0, mass_kg_ * a.z() / (std::cos(roll_rad) * std::cos(pitch_rad))));
    return true;
  }
  core::Vec3 disturbance_estimate_W_mps2() const noexcept override { return core::Vec3::Zero(); }

 private:
  PdGains g_;
  double mass_kg_, gravity_mps2_;
};

class PdAttitude final : public core::AttitudeController {
 public:
  explicit PdAttitude(const PdGains& g) : g_(g), mixer_(core::MixerParams{}) {}
  std::string_view name() const noexcept override { return "test-pd-attitude"; }
  void reset() noexcept override {}
  bool step(const core::AttitudeMeasurement& m, const core::AttitudeCommand& cmd, double,
            core::RotorSpeedCommand& out) noexcept override {
    if (!m.euler_rad.allFinite() || !m.euler_rate_radps.allFinite() || !std::isfinite(cmd.thrust_N)) return false;
    const core::Vec3& q_d = cmd.euler_rad();
    core::Vec3 e = m.euler_rad - q_d;
    e.z() = std::remainder(e.z(), 2.0 * M_PI);
    core::ScaledInputs u;
    u.thrust = mixer_.scaled_thrust(cmd.thrust_N);
    u.torque = -g_.att_kp * e - g_.att_kd * m.euler_rate_radps;
    out.speed_rpm = mixer_.mix_rpm(u);
    return true;
  }

 private:
  PdGains g_;
  core::Mixer mixer_;
};

core::ControllerPair make_pd(const PdGains& g, const core::VehicleParams& v) {
  return {std::make_unique<PdPosition>(g, v), std::make_unique<PdAttitude>(g)};
}

void register_test_pd_once() {
  static const bool done = [] {
    core::register_controller({"test-pd", "PD position and attitude loops (test only)", "this test"}, PdGains{}, make_pd);
    return true;
  }();
  (void)done;
}

TEST(CustomController, UnknownUntilRegisteredThenListed) {
  // ctest runs each case in a process of its own, and this file's first case runs first otherwise.
  const auto before = core::controller_names();
  ASSERT_EQ(std::find(before.begin(), before.end(), "test-pd"), before.end())
      << "test-pd is registered already: run this case in a fresh process (ctest does)";
  EXPECT_FALSE(core::is_registered("test-pd"));
  EXPECT_NE(testing_helpers::thrown_message<std::invalid_argument>([] { (void)core::default_gains("test-pd"); })
                .find("unknown controller 'test-pd'"),
            std::string::npos);
  register_test_pd_once();
  const auto names = core::controller_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "test-pd"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "dob"), names.end());   // the built-ins survive the link
  EXPECT_EQ(core::controller_info("test-pd").summary, "PD position and attitude loops (test only)");
  const core::GainSet g = core::default_gains("test-pd");
  const std::vector<std::string> expected = {"kp_per_s2", "kd_per_s", "att_kp", "att_kd", "max_tilt_rad"};
  EXPECT_EQ(g.names(), expected);
  EXPECT_EQ(g.fields()[1].doc.unit, "1/s");
  EXPECT_DOUBLE_EQ(g.fields()[2].default_value, 100.0);
}

TEST(CustomController, DuplicateNameIsRejected) {
  register_test_pd_once();
  try {
    core::register_controller({"test-pd", "again", "-"}, PdGains{}, make_pd);
    FAIL() << "a second 'test-pd' was accepted";
  } catch (const core::RegistrationError& e) {
    EXPECT_NE(std::string(e.what()).find("controller 'test-pd' is already registered"), std::string::npos) << e.what();
  }
  try {
    core::register_controller({"dob", "not the paper's", "-"}, PdGains{}, make_pd);
    FAIL() << "a second 'dob' was accepted";
  } catch (const core::RegistrationError& e) {
    EXPECT_NE(std::string(e.what()).find("'dob' is already registered"), std::string::npos) << e.what();
  }
  EXPECT_EQ(core::controller_info("dob").citation.substr(0, 4), "Dong");
}

// The name rules hold for every registration, in the tree or from a plugin: a controller's name
// names cells and files (a-z, 0-9, '-', '_'), and a gain's is what -g NAME=VALUE can spell.
TEST(CustomController, ANameAMatrixCannotSpellIsRejected) {
  for (const char* bad : {"Test-PD", "test pd", "", "../up"}) {
    const std::string why = testing_helpers::thrown_message<core::RegistrationError>(
        [&] { core::register_controller({bad, "bad", "-"}, PdGains{}, make_pd); });
    EXPECT_NE(why.find("the name must be non-empty, of a-z, 0-9, '-' and '_'"), std::string::npos) << bad << ": " << why;
    EXPECT_FALSE(core::is_registered(bad)) << bad;
  }
}

TEST(CustomController, GainsSetByNameAndValidated) {
  register_test_pd_once();
  core::GainSet g = core::default_gains("test-pd");
  g.set("kp_per_s2", 16.0);
  g.set("kd_per_s", 8.0);
  EXPECT_NO_THROW(g.validate());
  EXPECT_DOUBLE_EQ(g.as<PdGains>().kp_per_s2, 16.0);
  EXPECT_THROW(g.set("c1p_per_s", 1.0), core::UnknownGain);   // dob's gain, not this law's
  g.set("max_tilt_rad", 1.5);
  try {
    g.validate();
    FAIL();
  } catch (const core::InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "test-pd.max_tilt_rad = 1.5: must be in [0.05, 1]");
  }
  g.set("max_tilt_rad", 0.4);
  g.set("kd_per_s", 2.0);   // kd^2 = 4 < kp = 16: the struct's own rule, named against the controller
  try {
    (void)core::make_controller("test-pd", g, core::VehicleParams{});
    FAIL();
  } catch (const core::InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "test-pd.kd_per_s = 2: must be >= sqrt(kp_per_s2)");
  }
}

// The no-payload study (1 m climb from the ground, link jitter, motion-capture noise): the PD law
// has no integral, but nothing pushes it off (no payload, no wind) and the scaled mixer inverts
// eq 34 exactly at hover, so it settles. Critically damped at wn = 3 rad/s, 2 s after the step
// (window start) the error is (1 + 6) e^-6 = 1.7 % of the step, plus the link's delay.
// Measured: SSE 0.26 %, max |error| 2.7 % over [3, 12] s.
TEST(CustomController, FliesACatalogScenario) {
  register_test_pd_once();
  const Scenario s = parse_scenario_file(std::string(QUADFAULT_CATALOG_DIR) + "/no-payload.yaml");
  const plant::FlightModel config = make_flight_model(s);
  core::ControllerPair pair = core::make_controller("test-pd", core::default_gains("test-pd"), config.vehicle);
  const plant::FlightResult r = plant::fly(config, *pair.position, *pair.attitude);
  ASSERT_EQ(r.outcome, plant::FlightOutcome::completed) << r.message;
  const testing::Judgement j = testing::judge(s, r, *config.reference);
  std::printf("test-pd on no-payload: SSE %.3f %%, max |error| %.3f %% over [3, 12] s\n", j.sse_pct, j.max_error_percent);
  EXPECT_GT(j.samples, 100);
  EXPECT_LT(j.sse_pct, 2.0);
  EXPECT_LT(j.max_error_percent, 5.0);
}

}  // namespace
}  // namespace quadfault::faults
