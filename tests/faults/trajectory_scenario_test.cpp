// Scenario files with trajectory references (issue 14): every type reads back, builds the core
// reference it names, can be swept, and an infeasible one is rejected naming the peak and the limit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <numbers>
#include <string>

#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parameters.hpp"
#include "quadfault/faults/scenario_parser.hpp"

namespace quadfault::faults {
namespace {

std::string scenario_with(const std::string& reference) {
  return "name: t\nduration_s: 20\nseed: 1\ninitial: {position_W_m: [1, 0, 1], on_ground: false}\n"
         "reference: " + reference + "\ntracking: {tube_radius_m: 0.1}\n";
}

TEST(TrajectoryScenario, CircleReadsBackAndFliesTheCoreCircle) {
  const Scenario s = parse_scenario_text(
      scenario_with("{type: circle, centre_W_m: [0, 0, 1], radius_m: 1, plane: xy, period_s: 6.283185307179586, "
                    "direction: cw, start_s: 1, ramp_s: 3}"),
      "circle.yaml");
  const auto& c = std::get<CircleReferenceSpec>(s.reference);
  EXPECT_EQ(c.radius_m, 1.0);
  EXPECT_EQ(c.direction, 1);
  EXPECT_EQ(c.ramp_s, 3.0);
  const auto ref = make_reference(s.reference);
  // Period 2 pi s on a 1 m circle: 1 m/s; clockwise from +Z: the z of r x v is negative.
  const core::Reference r = ref->at(10.0);
  EXPECT_NEAR(r.vel_W_mps.norm(), 1.0, 1e-12);
  EXPECT_LT(r.pos_W_m.cross(r.vel_W_mps).z(), 0.0);
  EXPECT_EQ(ref->at(0.0).pos_W_m, core::Vec3(1, 0, 1));
}

TEST(TrajectoryScenario, Figure8AndLissajousAndMinSnapRead) {
  const Scenario f = parse_scenario_text(
      scenario_with("{type: figure8, centre_W_m: [1, 0, 1], amplitude_m: 1.5, peak_speed_mps: 1, start_s: 1}"), "f.yaml");
  // The figure-8 starts at its crossing and flies at the crossing's height.
  const auto figure8 = make_reference(f.reference);
  EXPECT_EQ(figure8->at(0.0).pos_W_m, core::Vec3(1, 0, 1));
  EXPECT_GT(figure8->at(5.0).vel_W_mps.norm(), 0.1);
  EXPECT_EQ(figure8->at(5.0).pos_W_m.z(), 1.0);
  const Scenario l = parse_scenario_text(
      scenario_with("{type: lissajous, centre_W_m: [1, 0, 1], amplitude_m: [1, 1, 0.2], harmonic: [1, 3, 2], "
                    "period_s: 20, start_s: 0}"),
      "l.yaml");
  EXPECT_EQ(std::get<LissajousReferenceSpec>(l.reference).harmonic, core::Vec3(1, 3, 2));
  const Scenario m = parse_scenario_text(
      scenario_with("{type: min_snap, waypoints_W_m: [[1, 0, 1], [2, 1, 1.5], [1, 2, 1]], average_speed_mps: 0.5, "
                    "start_s: 2}"),
      "m.yaml");
  const auto& spec = std::get<MinSnapReferenceSpec>(m.reference);
  ASSERT_EQ(spec.waypoints_W_m.size(), 3u);
  EXPECT_EQ(spec.waypoints_W_m[1], core::Vec3(2, 1, 1.5));
  EXPECT_EQ(make_reference(m.reference)->at(100.0).pos_W_m, core::Vec3(1, 2, 1));
  // Waypoints are sweepable by their dotted names.
  EXPECT_EQ(parameter(m, "reference.waypoints_W_m[1][2]"), 1.5);
  Scenario moved = m;
  set_parameter(moved, "reference.waypoints_W_m[1][2]", 1.25);
  EXPECT_EQ(std::get<MinSnapReferenceSpec>(moved.reference).waypoints_W_m[1].z(), 1.25);
}

TEST(TrajectoryScenario, BeyondTheTiltLimitNamesThePeakAndTheLimit) {
  try {
    (void)parse_scenario_text(
        scenario_with("{type: figure8, centre_W_m: [1, 0, 1], amplitude_m: 0.5, peak_speed_mps: 3, start_s: 1}"),
        "fast.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    // x = a sin(theta), y = (a / 2) sin(2 theta) with theta' = 3 / (sqrt 2 0.5) = 4.243 rad/s at
    // cruise: y'' = -2 a theta'^2 sin(2 theta) peaks at 18 m/s^2 at the turns, but the vector
    // |(x'', y'')| = a theta'^2 sqrt(sin^2 theta + 4 sin^2 2 theta) peaks at sqrt(289 / 64) a theta'^2
    // = 19.125 m/s^2 where sin^2 theta = 17 / 32. With eq 10's drag, (k / m) v |v| per axis, the
    // largest tilt atan(|a_xy + (k / m) v_xy |v_xy|| / g) is 1.097 rad, at a phase where |a| is
    // still 19.125 m/s^2 to 1e-4 (a scan of 2e5 phases): "needs a tilt of 1.1 rad (peak
    // acceleration 19.1 m/s^2" at %.3g, far beyond g tan 0.5 = 5.36 m/s^2. Measured: that text.
    const std::string what = e.what();
    EXPECT_EQ(e.key(), "reference.peak_speed_mps");
    EXPECT_NE(what.find("needs a tilt of 1.1 rad (peak acceleration 19.1 m/s^2"), std::string::npos) << what;
    EXPECT_NE(what.find("tilt limit 0.5 rad (5.36 m/s^2 in level flight)"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace quadfault::faults
