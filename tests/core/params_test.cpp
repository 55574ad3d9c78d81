// validate(): every parameter struct rejects bad values with the field and the value named.
#include <gtest/gtest.h>

#include <cmath>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/validation.hpp"

namespace qc = quadfault::core;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const qc::InvalidParameter& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Params, PaperDefaultsValidate) {
  EXPECT_NO_THROW(qc::VehicleParams{}.validate());
  for (const auto& name : qc::controller_names()) EXPECT_NO_THROW(qc::default_gains(name).validate());
}

TEST(Params, MessagesNameFieldAndValue) {
  qc::VehicleParams v;
  v.mass_kg = -0.5;
  EXPECT_EQ(message_of([&] { v.validate(); }), "VehicleParams.mass_kg = -0.5: must be > 0");
  qc::ControllerGains g;
  g.position.c2_per_s = std::nan("");
  EXPECT_EQ(message_of([&] { g.validate(); }), "BacksteppingParams.c2_per_s = nan: must be finite");
  g = qc::ControllerGains{};
  g.attitude.mixer.rotor.max_speed_rpm = 0.5;
  EXPECT_EQ(message_of([&] { g.validate(); }),
            "RotorCurve.max_speed_rpm = 0.5: must be > min_speed_rpm");
  g = qc::ControllerGains{};
  g.position.limits.max_tilt_rad = 2.0;
  EXPECT_NE(message_of([&] { g.validate(); }).find("InputLimits.max_tilt_rad = 2"), std::string::npos);
}

TEST(Registry, PaperVariants) {
  EXPECT_TRUE(qc::default_gains("dob").position.use_observer);
  EXPECT_FALSE(qc::default_gains("bs").position.use_observer);
  EXPECT_DOUBLE_EQ(qc::default_gains("bs").position.c1i_per_s2, 0.05);
  EXPECT_DOUBLE_EQ(qc::default_gains("bs-hi").position.c1i_per_s2, 0.5);
  EXPECT_THROW((void)qc::default_gains("pid"), std::invalid_argument);
  qc::ControllerGains g = qc::default_gains("dob");
  qc::set_gain(g, "observer_limit_mps2", 3.0);
  EXPECT_DOUBLE_EQ(g.position.observer_limit_mps2, 3.0);
  EXPECT_THROW(qc::set_gain(g, "c3", 1.0), std::invalid_argument);
  EXPECT_THROW((void)qc::make_controller("bs", qc::default_gains("dob"), qc::VehicleParams{}), std::invalid_argument);
  g.position.c1p_per_s = -1.0;
  EXPECT_THROW((void)qc::make_controller("dob", g, qc::VehicleParams{}), qc::InvalidParameter);
}
