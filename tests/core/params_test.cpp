// validate(): every parameter struct rejects bad values with the field and the value named.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfault/core/backstepping_gains.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/validation.hpp"
#include "thrown.hpp"

namespace qc = quadfault::core;

namespace {
std::string message_of(const std::function<void()>& f) { return quadfault::testing::thrown_message<qc::InvalidParameter>(f); }
}  // namespace

TEST(Params, PaperDefaultsValidate) {
  EXPECT_NO_THROW(qc::VehicleParams{}.validate());
  for (const auto& name : qc::controller_names()) EXPECT_NO_THROW(qc::default_gains(name).validate());
}

TEST(Params, MessagesNameFieldAndValue) {
  qc::VehicleParams v;
  v.mass_kg = -0.5;
  EXPECT_EQ(message_of([&] { v.validate(); }), "VehicleParams.mass_kg = -0.5: must be > 0");
  qc::BacksteppingParams p;
  p.c2_per_s = std::nan("");
  EXPECT_EQ(message_of([&] { p.validate(); }), "BacksteppingParams.c2_per_s = nan: must be finite");
  qc::MixerParams m;
  m.rotor.max_speed_rpm = 0.5;
  EXPECT_EQ(message_of([&] { m.validate(); }), "RotorCurve.max_speed_rpm = 0.5: must be > min_speed_rpm (1)");
  qc::InputLimits l;
  l.max_tilt_rad = 2.0;
  EXPECT_EQ(message_of([&] { l.validate(); }), "InputLimits.max_tilt_rad = 2: must be in [0.001, 1.5]");
}

// Through the registry the same rules name the controller and the gain as set by name.
TEST(Params, GainErrorsNameControllerAndGain) {
  qc::GainSet g = qc::default_gains("dob");
  g.set("c2_per_s", -1.0);
  EXPECT_EQ(message_of([&] { g.validate(); }), "dob.c2_per_s = -1: must be > 0");
  g = qc::default_gains("bs-hi");
  g.set("max_tilt_rad", 2.0);
  EXPECT_EQ(message_of([&] { g.validate(); }), "bs-hi.max_tilt_rad = 2: must be in [0.001, 1.5]");
  // A rule across two gains (InputLimits::validate) is restated against the controller too.
  g = qc::default_gains("bs");
  g.set("max_thrust_N", 1.0);
  g.set("min_thrust_N", 2.0);
  EXPECT_EQ(message_of([&] { g.validate(); }), "bs.max_thrust_N = 1: must be > min_thrust_N (2)");
  // pid's rules across gains name the PX4 parameters a user sets, not the law's fields.
  g = qc::default_gains("pid");
  g.set("mpc_thr_min", 0.6);
  g.set("mpc_thr_max", 0.5);
  EXPECT_EQ(message_of([&] { g.validate(); }), "pid.mpc_thr_max = 0.5: must be > mpc_thr_min (0.6)");
  g = qc::default_gains("pid");
  g.set("mpc_thr_max", 0.2);
  EXPECT_EQ(message_of([&] { g.validate(); }), "pid.mpc_thr_max = 0.2: must be > mpc_thr_xy_marg (0.3)");
}

TEST(Registry, PaperVariants) {
  const qc::GainSet dob = qc::default_gains("dob");
  EXPECT_TRUE(dob.as<qc::BacksteppingGains>().position.use_observer);
  EXPECT_FALSE(qc::default_gains("bs").as<qc::BacksteppingGains>().position.use_observer);
  EXPECT_DOUBLE_EQ(qc::default_gains("bs").get("c1i_per_s2"), 0.05);
  EXPECT_DOUBLE_EQ(qc::default_gains("bs-hi").get("c1i_per_s2"), 0.5);
  EXPECT_NE(quadfault::testing::thrown_message<std::invalid_argument>([] { (void)qc::default_gains("no-such-law"); })
                .find("unknown controller 'no-such-law' (known: "),
            std::string::npos);
  qc::GainSet g = qc::default_gains("dob");
  g.set("observer_limit_mps2", 3.0);
  EXPECT_DOUBLE_EQ(g.as<qc::BacksteppingGains>().position.observer_limit_mps2, 3.0);
  EXPECT_THROW(g.set("c3", 1.0), qc::UnknownGain);
  // The gains of one registration cannot build another (bs has no observer; dob's gains would switch it on).
  EXPECT_EQ(quadfault::testing::thrown_message<std::invalid_argument>(
                [] { (void)qc::make_controller("bs", qc::default_gains("dob"), qc::VehicleParams{}); }),
            "controller 'bs' given the gains of 'dob'");
  g.set("c1p_per_s", -1.0);
  EXPECT_THROW((void)qc::make_controller("dob", g, qc::VehicleParams{}), qc::InvalidParameter);
}

// The paper's gains as the listing shows them: the fourteen names of eq 15-25 and 37 with the
// defaults of eq 37-39.
TEST(Registry, PaperGainsAreReflected) {
  const qc::GainSet g = qc::default_gains("dob");
  const std::vector<std::string> expected = {"c1p_per_s", "c1i_per_s2", "c2_per_s", "observer_bandwidth_radps",
                                             "observer_limit_mps2", "max_tilt_rad", "min_thrust_N", "max_thrust_N",
                                             "ka_per_s", "kr_s_per_rad", "thrust_gain_rpm", "roll_gain_rpm", "pitch_gain_rpm",
                                             "yaw_gain_rpm"};
  EXPECT_EQ(g.names(), expected);
  EXPECT_DOUBLE_EQ(g.fields()[0].default_value, 2.0);   // c1p, eq 39
  EXPECT_EQ(g.fields()[0].doc.unit, "1/s");
  EXPECT_DOUBLE_EQ(g.get("ka_per_s"), 10.0);            // eq 38
  EXPECT_DOUBLE_EQ(g.get("thrust_gain_rpm"), 4000.0);   // eq 37
  EXPECT_EQ(qc::controller_info("dob").citation.substr(0, 26), "Dong, Gu, Zhu, Ding (2014)");
}
