// The trajectory references (hover, circle, Lissajous, figure-8, minimum snap): each derivative
// against a central difference of the one below it, the geometry each curve must have, the minimum-snap
// conditions and its closed form for two waypoints, and the feasibility check.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include "quadfault/core/circle_reference.hpp"
#include "quadfault/core/figure8_reference.hpp"
#include "quadfault/core/hover_reference.hpp"
#include "quadfault/core/lissajous_reference.hpp"
#include "quadfault/core/min_snap_reference.hpp"
#include "quadfault/core/detail/reference_feasibility.hpp"
#include "quadfault/core/validation.hpp"

namespace qc = quadfault::core;
using qc::Vec3;

namespace {

/// Derivative n of r (0 = position .. 4 = snap).
Vec3 derivative(const qc::Reference& r, int n) {
  switch (n) {
    case 0: return r.pos_W_m;
    case 1: return r.vel_W_mps;
    case 2: return r.acc_W_mps2;
    case 3: return r.jerk_W_mps3;
    default: return r.snap_W_mps4;
  }
}

/// Derivative n+1 against the central difference of derivative n, h = 1e-5 s. The truncation error
/// is h^2/6 |d^(n+3)| (below 1e-9 for these curves, whose higher derivatives are O(10..1e3)) and the
/// rounding error 1e-16 |d^(n)| / h (below 1e-9): 1e-6 relative to the scale leaves a wide margin
/// (measured on the circle: 6e-10).
void expect_derivatives_match(const qc::ReferenceTrajectory& ref, const std::vector<double>& times_s) {
  constexpr double h = 1e-5;
  for (const double t : times_s) {
    const qc::Reference minus = ref.at(t - h), plus = ref.at(t + h), mid = ref.at(t);
    for (int n = 0; n < 4; ++n) {
      const Vec3 difference = (derivative(plus, n) - derivative(minus, n)) / (2.0 * h);
      const Vec3 analytic = derivative(mid, n + 1);
      const double scale = std::max(1.0, analytic.norm());
      EXPECT_LT((difference - analytic).norm(), 1e-6 * scale)
          << "derivative " << n + 1 << " at t = " << t << ": analytic " << analytic.transpose()
          << ", difference " << difference.transpose();
    }
    EXPECT_NEAR((plus.yaw_rad - minus.yaw_rad) / (2.0 * h), mid.yaw_rate_radps, 1e-9);
  }
}

qc::CircleParams circle_params() {
  qc::CircleParams p;
  p.centre_W_m = Vec3(0.5, -0.2, 1.5);
  p.radius_m = 1.2;
  p.speed_mps = 2.0;
  p.phase_rad = 0.3;
  p.start_s = 1.0;
  p.ramp_s = 2.0;
  return p;
}

qc::MinSnapParams six_waypoints() {
  qc::MinSnapParams p;
  p.waypoints_W_m = {Vec3(0, 0, 1), Vec3(1, 0.5, 1.2), Vec3(2, 0, 1.5), Vec3(1.5, -1, 1.2), Vec3(0.5, -0.8, 1),
                   Vec3(0, 0, 1)};
  p.average_speed_mps = 1.0;
  p.start_s = 2.0;
  return p;
}

}  // namespace

TEST(Hover, HoldsThePointWithEveryDerivativeZero) {
  const qc::HoverReference ref(Vec3(1, 2, 3), 0.4);
  const qc::Reference r = ref.at(17.0);
  EXPECT_EQ(r.pos_W_m, Vec3(1, 2, 3));
  EXPECT_EQ(r.yaw_rad, 0.4);
  EXPECT_EQ(r.vel_W_mps + r.acc_W_mps2 + r.jerk_W_mps3 + r.snap_W_mps4, Vec3::Zero());
  EXPECT_EQ(r.position_loop, Vec3::Ones());
}

TEST(Circle, DerivativesMatchFiniteDifferencesInTheRampAndAtCruise) {
  const qc::CircleReference ref(circle_params());
  expect_derivatives_match(ref, {1.3, 1.9, 2.0, 2.6, 3.5, 7.77});
  qc::CircleParams other = circle_params();
  other.plane = qc::CirclePlane::yz;
  other.direction = -1;
  expect_derivatives_match(qc::CircleReference(other), {1.5, 2.5, 9.0});
}

TEST(Circle, CruisesOnTheCircleAtTheSpeedWithCentripetalAcceleration) {
  const qc::CircleParams p = circle_params();
  const qc::CircleReference ref(p);
  for (const double t : {3.5, 5.0, 11.2}) {
    const qc::Reference r = ref.at(t);
    // v^2 / r = 4 / 1.2 m/s^2 towards the centre; no tangential acceleration, jerk v^3 / r^2.
    EXPECT_NEAR((r.pos_W_m - p.centre_W_m).norm(), p.radius_m, 1e-12);
    EXPECT_NEAR(r.pos_W_m.z(), p.centre_W_m.z(), 1e-12);
    EXPECT_NEAR(r.vel_W_mps.norm(), p.speed_mps, 1e-12);
    EXPECT_LT((r.acc_W_mps2 + 4.0 / 1.44 * (r.pos_W_m - p.centre_W_m)).norm(), 1e-12);
    EXPECT_NEAR(r.jerk_W_mps3.norm(), 8.0 / 1.44, 1e-12);
  }
  // Counter-clockwise from +Z: the cross product of radius and velocity points up.
  const qc::Reference r = ref.at(4.0);
  EXPECT_GT((r.pos_W_m - p.centre_W_m).cross(r.vel_W_mps).z(), 0.0);
  // The start point is held before start_s, at the phase angle, with everything else zero.
  const qc::Reference held = ref.at(0.5);
  EXPECT_LT((held.pos_W_m - (p.centre_W_m + 1.2 * Vec3(std::cos(0.3), std::sin(0.3), 0.0))).norm(), 1e-15);
  EXPECT_EQ(held.vel_W_mps + held.acc_W_mps2, Vec3::Zero());
}

TEST(Circle, AccelerationAndJerkAreContinuousAtBothEndsOfTheRamp) {
  const qc::CircleReference ref(circle_params());
  for (const double knot : {1.0, 3.0}) {
    const qc::Reference before = ref.at(knot - 1e-9), after = ref.at(knot + 1e-9);
    // Over 2e-9 s the acceleration moves by jerk * 2e-9 (jerk < 10): 1e-7 is the continuity bound.
    EXPECT_LT((before.acc_W_mps2 - after.acc_W_mps2).norm(), 1e-7) << "at " << knot;
    EXPECT_LT((before.jerk_W_mps3 - after.jerk_W_mps3).norm(), 1e-6) << "at " << knot;
  }
}

TEST(Circle, RejectsImpossibleParameters) {
  qc::CircleParams p = circle_params();
  p.radius_m = 0.0;
  EXPECT_THROW(qc::CircleReference{p}, qc::InvalidParameter);
  p = circle_params();
  p.speed_mps = std::nan("");
  EXPECT_THROW(qc::CircleReference{p}, qc::InvalidParameter);
  p = circle_params();
  p.direction = 0;
  EXPECT_THROW(qc::CircleReference{p}, qc::InvalidParameter);
  p = circle_params();
  p.ramp_s = 0.0;
  EXPECT_THROW(qc::CircleReference{p}, qc::InvalidParameter);
}

TEST(Lissajous, DerivativesMatchFiniteDifferences) {
  qc::LissajousParams p;
  p.amplitude_m = Vec3(1.0, 0.7, 0.3);
  p.harmonic = Vec3(3.0, 2.0, 1.0);
  p.phase_rad = Vec3(0.5, 0.0, 1.0);
  p.period_s = 8.0;
  p.start_s = 0.5;
  p.ramp_s = 3.0;
  expect_derivatives_match(qc::LissajousReference(p), {0.7, 2.0, 3.4, 4.1, 9.3});
}

TEST(Figure8, IsGeronosLemniscateWithThePeakSpeedAtTheCrossing) {
  qc::Figure8Params f;
  f.centre_W_m = Vec3(0, 0, 1);
  f.amplitude_m = 1.5;
  f.peak_speed_mps = 3.0;
  f.ramp_s = 2.0;
  const qc::LissajousReference ref(qc::figure8_params(f));
  expect_derivatives_match(ref, {0.5, 1.0, 2.5, 6.0});
  // theta' = v / (sqrt 2 a) = 1.414 rad/s once ramped in: the crossing (theta = 0 mod pi) comes every
  // pi / theta' s; the ramp covers theta' * ramp / 2 of phase, so theta = pi at t = 1 + (pi - 1.414)/1.414.
  const double rate = 3.0 / (std::numbers::sqrt2 * 1.5);
  const double t_cross = 2.0 + (std::numbers::pi - rate * 1.0) / rate;
  const qc::Reference crossing = ref.at(t_cross);
  EXPECT_LT((crossing.pos_W_m - f.centre_W_m).norm(), 1e-12);
  EXPECT_NEAR(crossing.vel_W_mps.norm(), 3.0, 1e-12);
  for (double t = 2.0; t < 12.0; t += 0.37) {
    const qc::Reference r = ref.at(t);
    const double x = r.pos_W_m.x(), y = r.pos_W_m.y(), a = f.amplitude_m;
    // Gerono's lemniscate, implicitly: x^4 = a^2 (x^2 - y^2).
    EXPECT_NEAR(x * x * x * x, a * a * (x * x - y * y), 1e-12);
    EXPECT_EQ(r.pos_W_m.z(), 1.0);
    EXPECT_LE(r.vel_W_mps.norm(), 3.0 + 1e-12);
  }
}

TEST(MinSnap, TwoWaypointsGiveTheClosedFormRestToRestPolynomial) {
  qc::MinSnapParams p;
  const Vec3 w0(1, 2, 1), w1(3, -1, 2.5);
  p.waypoints_W_m = {w0, w1};
  p.average_speed_mps = 0.8;
  p.start_s = 1.0;
  const qc::MinSnapReference ref(p);
  const double T = (w1 - w0).norm() / 0.8;
  EXPECT_NEAR(ref.end_s(), 1.0 + T, 1e-12);
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    const qc::Reference r = ref.at(1.0 + s * T);
    // h = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7 and its derivatives (divided by T per order).
    const double h = s * s * s * s * (35 - 84 * s + 70 * s * s - 20 * s * s * s);
    const double dh = s * s * s * (140 - 420 * s + 420 * s * s - 140 * s * s * s);
    const double d2h = s * s * (420 - 1680 * s + 2100 * s * s - 840 * s * s * s);
    const double d3h = s * (840 - 5040 * s + 8400 * s * s - 4200 * s * s * s);
    const double d4h = 840 - 10080 * s + 25200 * s * s - 16800 * s * s * s;
    // Solved by LU from an 8x8 system: agreement to 1e-9 (position measured: 3e-14).
    EXPECT_LT((r.pos_W_m - (w0 + h * (w1 - w0))).norm(), 1e-9) << s;
    EXPECT_LT((r.vel_W_mps - dh / T * (w1 - w0)).norm(), 1e-9) << s;
    EXPECT_LT((r.acc_W_mps2 - d2h / (T * T) * (w1 - w0)).norm(), 1e-9) << s;
    EXPECT_LT((r.jerk_W_mps3 - d3h / (T * T * T) * (w1 - w0)).norm(), 1e-9) << s;
    // Snap jumps at both rest ends by design (840 |w1 - w0| / T^4 inside, 0 in the hold), so it is
    // compared inside the segment only.
    if (s > 0.0 && s < 1.0 - 1e-9) {
      EXPECT_LT((r.snap_W_mps4 - d4h / (T * T * T * T) * (w1 - w0)).norm(), 1e-8) << s;
    }
  }
}

TEST(MinSnap, HitsEveryWaypointAtItsTimeAndIsContinuousToSnap) {
  const qc::MinSnapParams p = six_waypoints();
  const qc::MinSnapReference ref(p);
  double t_s = p.start_s;
  for (std::size_t k = 0; k < p.waypoints_W_m.size(); ++k) {
    if (k > 0) t_s += (p.waypoints_W_m[k] - p.waypoints_W_m[k - 1]).norm() / p.average_speed_mps;
    EXPECT_NEAR(ref.waypoint_time_s(k), t_s, 1e-12);
    EXPECT_LT((ref.at(t_s).pos_W_m - p.waypoints_W_m[k]).norm(), 1e-9) << "waypoint " << k;
  }
  for (std::size_t k = 1; k + 1 < p.waypoints_W_m.size(); ++k) {
    const double knot = ref.waypoint_time_s(k);
    const qc::Reference before = ref.at(knot - 1e-9), after = ref.at(knot + 1e-9);
    // Over 2e-9 s derivative n moves by 2e-9 |d^(n+1)| (< 1e3 here): 1e-6 bounds a continuous one;
    // a jump (what a spline continuous only to jerk shows in snap) would be O(1..100).
    for (int n = 0; n <= 4; ++n)
      EXPECT_LT((derivative(before, n) - derivative(after, n)).norm(), 1e-6)
          << "derivative " << n << " at waypoint " << k;
  }
  expect_derivatives_match(ref, {2.3, 3.1, 4.4, 6.0, 8.2});
}

TEST(MinSnap, StartsAndEndsAtRest) {
  const qc::MinSnapReference ref(six_waypoints());
  for (const double t : {2.0 + 1e-9, ref.end_s() - 1e-9, 1.0, ref.end_s() + 3.0}) {
    const qc::Reference r = ref.at(t);
    EXPECT_LT(r.vel_W_mps.norm(), 1e-8) << t;
    EXPECT_LT(r.acc_W_mps2.norm(), 1e-8) << t;
    EXPECT_LT(r.jerk_W_mps3.norm(), 1e-6) << t;
  }
  EXPECT_EQ(ref.at(100.0).pos_W_m, Vec3(0, 0, 1));
}

TEST(MinSnap, HasLessSnapThanTheSameWaypointsContinuousOnlyAtTheirPositions) {
  // Independent comparison: piecewise rest-to-rest septics through the same waypoints at the same
  // times (stopping at every waypoint) are admissible, so the minimum's integral of |snap|^2 must be
  // smaller. Integrated by the midpoint rule with 2000 steps per segment (error < 1e-4 relative).
  const qc::MinSnapParams p = six_waypoints();
  const qc::MinSnapReference ref(p);
  double optimal = 0.0, stopping = 0.0;
  for (std::size_t k = 0; k + 1 < p.waypoints_W_m.size(); ++k) {
    const double t0 = ref.waypoint_time_s(k), T = ref.waypoint_time_s(k + 1) - t0;
    qc::MinSnapParams one;
    one.waypoints_W_m = {p.waypoints_W_m[k], p.waypoints_W_m[k + 1]};
    one.average_speed_mps = p.average_speed_mps;
    one.start_s = t0;
    const qc::MinSnapReference piece(one);
    for (int i = 0; i < 2000; ++i) {
      const double t = t0 + (i + 0.5) * T / 2000;
      optimal += ref.at(t).snap_W_mps4.squaredNorm() * T / 2000;
      stopping += piece.at(t).snap_W_mps4.squaredNorm() * T / 2000;
    }
  }
  EXPECT_LT(optimal, 0.5 * stopping);
}

TEST(MinSnap, RejectsTooFewOrRepeatedWaypoints) {
  qc::MinSnapParams p;
  p.waypoints_W_m = {Vec3(0, 0, 1)};
  EXPECT_THROW(qc::MinSnapReference{p}, qc::InvalidParameter);
  p.waypoints_W_m = {Vec3(0, 0, 1), Vec3(0, 0, 1)};
  EXPECT_THROW(qc::MinSnapReference{p}, qc::InvalidParameter);
  p.waypoints_W_m = {Vec3(0, 0, 1), Vec3(1, 0, std::nan(""))};
  EXPECT_THROW(qc::MinSnapReference{p}, qc::InvalidParameter);
  p.waypoints_W_m = {Vec3(0, 0, 1), Vec3(1, 0, 1)};
  p.average_speed_mps = 0.0;
  EXPECT_THROW(qc::MinSnapReference{p}, qc::InvalidParameter);
}

TEST(Feasibility, AcceptsAModerateCircleAndRejectsOneBeyondTheTiltLimit) {
  const qc::VehicleParams vehicle;
  const qc::InputLimits limits;  // 0.5 rad: g tan 0.5 = 5.36 m/s^2 in level flight
  qc::CircleParams p;
  p.radius_m = 1.0;
  p.speed_mps = 2.0;
  const qc::ReferenceDemand ok = qc::reference_demand(qc::CircleReference(p), 0.0, 20.0, vehicle);
  // Independently, at cruise: centripetal v^2/r towards the centre plus eq 10's per-axis drag
  // -(k/m) (v_x |v_x|, v_y |v_y|), which is not quite tangential; the ramp-in asks for less (its
  // tangential r theta'' <= 0.6 m/s^2 comes while theta' is still low). Largest tilt over the angle:
  double expected_tilt = 0.0;
  for (double phi = 0.0; phi < 2.0 * std::numbers::pi; phi += 1e-4) {
    const Vec3 v = 2.0 * Vec3(-std::sin(phi), std::cos(phi), 0.0);
    const Vec3 a = -4.0 * Vec3(std::cos(phi), std::sin(phi), 0.0) -
                   (0.017 / 0.547) * Vec3(v.x() * std::abs(v.x()), v.y() * std::abs(v.y()), 0.0);
    expected_tilt = std::max(expected_tilt, std::atan(a.norm() / 9.81));
  }
  // 1 ms sampling of a 2 rad/s phase: the sampled peak sits within 1e-4 of the maximum (measured: 1e-13).
  EXPECT_NEAR(ok.peak_tilt_rad, expected_tilt, 1e-4);
  EXPECT_EQ(qc::infeasibility(ok, vehicle, limits), "");
  p.speed_mps = 3.0;  // 9 m/s^2: tilt 0.75 rad
  const qc::ReferenceDemand bad = qc::reference_demand(qc::CircleReference(p), 0.0, 20.0, vehicle);
  EXPECT_NEAR(bad.peak_acc_mps2, 9.0, 0.05);
  const std::string why = qc::infeasibility(bad, vehicle, limits);
  EXPECT_NE(why.find("tilt limit 0.5 rad"), std::string::npos) << why;
  EXPECT_NE(why.find("peak acceleration 9"), std::string::npos) << why;
  EXPECT_NE(why.find("5.36 m/s^2 in level flight"), std::string::npos) << why;
}

TEST(Feasibility, RejectsADiveFasterThanGravityAndTooMuchThrust) {
  const qc::VehicleParams vehicle;
  qc::InputLimits limits;
  qc::CircleParams p;  // vertical circle: at the top the centripetal acceleration points down
  p.plane = qc::CirclePlane::xz;
  p.radius_m = 0.5;
  p.speed_mps = 3.0;  // 18 m/s^2 > g
  const qc::ReferenceDemand dive = qc::reference_demand(qc::CircleReference(p), 0.0, 10.0, vehicle);
  EXPECT_NE(qc::infeasibility(dive, vehicle, limits).find("downward thrust"), std::string::npos);
  const qc::ReferenceDemand hover = qc::reference_demand(qc::HoverReference(Vec3(0, 0, 1)), 0.0, 1.0, vehicle);
  EXPECT_NEAR(hover.peak_thrust_N, 0.547 * 9.81, 1e-12);
  limits.max_thrust_N = 5.0;  // below the hover thrust 5.37 N
  EXPECT_NE(qc::infeasibility(hover, vehicle, limits).find("thrust limit 5 N"), std::string::npos);
}
