#include "quadfault/faults/trajectory_specs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "quadfault/core/circle_reference.hpp"
#include "quadfault/core/figure8_reference.hpp"
#include "quadfault/core/lissajous_reference.hpp"
#include "quadfault/core/min_snap_reference.hpp"
#include "quadfault/core/detail/reference_feasibility.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/vector_checks.hpp"

namespace quadfault::faults {

namespace {

using Ptr = std::shared_ptr<const core::ReferenceTrajectory>;

void validate_start_time(double start_s, double duration_s) {
  require_finite("start_s", start_s);
  if (!(start_s >= 0.0 && start_s < duration_s))
    throw InvalidParameter("start_s", number_text(start_s),
                       fmt::format("must be in [0, duration_s = {})", number_text(duration_s)));
}

/// Exactly one of a and b (named a_key, b_key), > 0.
void one_positive(std::string_view a_key, const std::optional<double>& a, std::string_view b_key,
                  const std::optional<double>& b) {
  if (a.has_value() == b.has_value())
    throw InvalidParameter(std::string(a_key), a ? number_text(*a) : "",
                       fmt::format("give exactly one of {} and {}", a_key, b_key));
  if (a) require_positive(a_key, *a);
  if (b) require_positive(b_key, *b);
}

/// A field and its value as an error names them.
struct Named {
  std::string_view key;
  std::string value;
};

/// The demand of ref over the flight against the default limits, thrown at its speed field, and its
/// distance from the origin against reference_reach_m(), thrown at its size field.
void check_demand(const core::ReferenceTrajectory& ref, double duration_s, const Named& speed, const Named& size) {
  const core::VehicleParams vehicle;
  const core::InputLimits limits;
  const core::ReferenceDemand demand = core::reference_demand(ref, 0.0, duration_s, vehicle);
  const std::string why = core::infeasibility(demand, vehicle, limits);
  if (!why.empty()) throw InvalidParameter(std::string(speed.key), speed.value, "the trajectory " + why);
  if (!(demand.peak_distance_m <= reference_reach_m()))
    throw InvalidParameter(std::string(size.key), size.value,
                           fmt::format("the trajectory reaches {} m from the origin at t = {:.6g} s, beyond the {} m "
                                       "within which a flight must stay (beyond it a flight counts as diverged)",
                                       number_text(demand.peak_distance_m), demand.peak_distance_at_s,
                                       number_text(reference_reach_m())));
}

/// Every axis of a Lissajous curve (and of a figure 8, one) repeats no faster than one period per
/// kShortestJudged_s: a faster one can put every sample of the demand check on a zero of its
/// acceleration (1 kHz at 1 mm, 3.9e4 m/s^2, passed), thrown at the field that sets its speed.
void require_judged_frequencies(const core::LissajousParams& p, const Named& speed) {
  for (int i = 0; i < 3; ++i) {
    if (p.amplitude_m[i] == 0.0 || p.harmonic[i] == 0.0) continue;
    const double axis_period_s = p.period_s / std::abs(p.harmonic[i]);
    if (!(axis_period_s >= core::kShortestJudged_s))
      throw InvalidParameter(std::string(speed.key), speed.value,
                             fmt::format("axis {} would repeat every {:.3g} s, under the {} s the feasibility check "
                                         "(sampled every {} s) can judge",
                                         "xyz"[i], axis_period_s, number_text(core::kShortestJudged_s),
                                         number_text(core::kDemandStep_s)));
  }
}

/// The trajectory as a flight builds it; a rule of the built trajectory that its parameters break
/// (a derived speed that overflows, a solve that misses a waypoint) is reported at `at`.
template <class Spec>
Ptr built(const Spec& r, const Named& at) {
  try {
    return make_trajectory(r);
  } catch (const core::InvalidParameter& e) {
    throw InvalidParameter(std::string(at.key), at.value, fmt::format("the trajectory cannot be built: {}", e.what()));
  }
}

/// A size beyond twice the reach puts every point of the trajectory out of reach, wherever its centre.
void require_size_within_reach(std::string_view key, double size_m) {
  require_positive(key, size_m);
  if (!(size_m <= 2.0 * reference_reach_m()))
    throw InvalidParameter(std::string(key), number_text(size_m),
                           fmt::format("must be at most {} m: a larger trajectory cannot come within {} m of the origin",
                                       number_text(2.0 * reference_reach_m()), number_text(reference_reach_m())));
}

double circle_speed_mps(const CircleReferenceSpec& r) {
  return r.speed_mps ? *r.speed_mps : 2.0 * std::numbers::pi * r.radius_m / r.period_s.value_or(1.0);
}

double figure8_peak_speed_mps(const Figure8ReferenceSpec& r) {
  return r.peak_speed_mps ? *r.peak_speed_mps
                          : std::numbers::sqrt2 * r.amplitude_m * 2.0 * std::numbers::pi / r.period_s.value_or(1.0);
}

/// The Lissajous curve a figure 8 is (core::figure8_params; throws core::InvalidParameter).
core::LissajousParams lissajous_params(const Figure8ReferenceSpec& r) {
  core::Figure8Params p;
  p.centre_W_m = r.centre_W_m;
  p.amplitude_m = r.amplitude_m;
  p.peak_speed_mps = figure8_peak_speed_mps(r);
  r.copy_start_to(p);
  return core::figure8_params(p);
}

core::LissajousParams lissajous_params(const LissajousReferenceSpec& r) {
  core::LissajousParams p;
  p.centre_W_m = r.centre_W_m;
  p.amplitude_m = r.amplitude_m;
  p.harmonic = r.harmonic;
  p.phase_rad = r.phase_rad;
  p.period_s = r.period_s;
  r.copy_start_to(p);
  return p;
}

}  // namespace

void RampedStart::validate_start(double duration_s) const {
  validate_start_time(start_s, duration_s);
  require_positive("ramp_s", ramp_s);
  if (ramp_s < core::kShortestJudged_s)
    throw InvalidParameter("ramp_s", number_text(ramp_s),
                           fmt::format("is under the {} s the feasibility check (sampled every {} s) can judge: a "
                                       "shorter ramp passes between its samples",
                                       number_text(core::kShortestJudged_s), number_text(core::kDemandStep_s)));
  require_finite("yaw_rad", yaw_rad);
}

Ptr make_trajectory(const CircleReferenceSpec& r) {
  core::CircleParams p;
  p.centre_W_m = r.centre_W_m;
  p.radius_m = r.radius_m;
  p.plane = static_cast<core::CirclePlane>(r.plane);
  p.speed_mps = circle_speed_mps(r);
  p.direction = r.direction == 0 ? 1 : -1;
  p.phase_rad = r.phase_rad;
  r.copy_start_to(p);
  return std::make_shared<core::CircleReference>(p);
}

Ptr make_trajectory(const Figure8ReferenceSpec& r) { return std::make_shared<core::LissajousReference>(lissajous_params(r)); }

Ptr make_trajectory(const LissajousReferenceSpec& r) { return std::make_shared<core::LissajousReference>(lissajous_params(r)); }

Ptr make_trajectory(const MinSnapReferenceSpec& r) {
  core::MinSnapParams p;
  p.waypoints_W_m = r.waypoints_W_m;
  p.average_speed_mps = r.average_speed_mps;
  p.start_s = r.start_s;
  p.yaw_rad = r.yaw_rad;
  return std::make_shared<core::MinSnapReference>(p);
}

void validate_trajectory(const CircleReferenceSpec& r, double duration_s) {
  require_within_reach("centre_W_m", r.centre_W_m);
  require_size_within_reach("radius_m", r.radius_m);
  one_positive("speed_mps", r.speed_mps, "period_s", r.period_s);
  require_finite("phase_rad", r.phase_rad);
  r.validate_start(duration_s);
  const Named speed{r.speed_mps ? "speed_mps" : "period_s", number_text(r.speed_mps ? *r.speed_mps : *r.period_s)};
  check_demand(*built(r, speed), duration_s, speed, {"radius_m", number_text(r.radius_m)});
}

void validate_trajectory(const Figure8ReferenceSpec& r, double duration_s) {
  require_within_reach("centre_W_m", r.centre_W_m);
  require_size_within_reach("amplitude_m", r.amplitude_m);
  one_positive("peak_speed_mps", r.peak_speed_mps, "period_s", r.period_s);
  r.validate_start(duration_s);
  const Named speed{r.peak_speed_mps ? "peak_speed_mps" : "period_s",
                    number_text(r.peak_speed_mps ? *r.peak_speed_mps : *r.period_s)};
  const Ptr ref = built(r, speed);
  require_judged_frequencies(lissajous_params(r), speed);
  check_demand(*ref, duration_s, speed, {"amplitude_m", number_text(r.amplitude_m)});
}

void validate_trajectory(const LissajousReferenceSpec& r, double duration_s) {
  require_within_reach("centre_W_m", r.centre_W_m);
  require_finite("amplitude_m", r.amplitude_m);
  for (int i = 0; i < 3; ++i)
    if (r.amplitude_m[i] < 0.0)
      throw InvalidParameter(fmt::format("amplitude_m[{}]", i), number_text(r.amplitude_m[i]), "must be >= 0");
  if (!(r.amplitude_m.maxCoeff() > 0.0))
    throw InvalidParameter("amplitude_m", vector_text(r.amplitude_m), "needs one axis > 0");
  for (int i = 0; i < 3; ++i)
    if (r.amplitude_m[i] > 0.0) require_size_within_reach(fmt::format("amplitude_m[{}]", i), r.amplitude_m[i]);
  require_finite("harmonic", r.harmonic);
  require_finite("phase_rad", r.phase_rad);
  require_positive("period_s", r.period_s);
  r.validate_start(duration_s);
  const Named period{"period_s", number_text(r.period_s)};
  const Ptr ref = built(r, period);
  require_judged_frequencies(lissajous_params(r), period);
  check_demand(*ref, duration_s, period, {"amplitude_m", vector_text(r.amplitude_m)});
}

void validate_trajectory(const MinSnapReferenceSpec& r, double duration_s) {
  // The coefficients come from one dense solve of 8 (N - 1) equations, whose cost grows with the
  // cube of N: 100 waypoints took 0.26 s to read and check, and over 20 s under the sanitizers
  // (the fuzz target's limit); 400 took 30 s. 32 take under 1/30 of 100's.
  constexpr std::size_t kMaxWaypoints = 32;
  if (r.waypoints_W_m.size() < 2 || r.waypoints_W_m.size() > kMaxWaypoints)
    throw InvalidParameter("waypoints_W_m", std::to_string(r.waypoints_W_m.size()) + " waypoint(s)",
                           fmt::format("needs 2 to {} distinct waypoints", kMaxWaypoints));
  for (std::size_t k = 0; k < r.waypoints_W_m.size(); ++k) {
    require_within_reach(fmt::format("waypoints_W_m[{}]", k), r.waypoints_W_m[k]);
    if (k > 0 && r.waypoints_W_m[k] == r.waypoints_W_m[k - 1])
      throw InvalidParameter(fmt::format("waypoints_W_m[{}]", k), vector_text(r.waypoints_W_m[k]),
                         "repeats the waypoint before it (a segment of zero length)");
  }
  require_positive("average_speed_mps", r.average_speed_mps);
  validate_start_time(r.start_s, duration_s);
  require_finite("yaw_rad", r.yaw_rad);
  const Named waypoints{"waypoints_W_m", fmt::format("{} waypoints", r.waypoints_W_m.size())};
  const Named speed{"average_speed_mps", number_text(r.average_speed_mps)};
  const Ptr ref = built(r, waypoints);
  // A segment must last kShortestJudged_s for the demand check to see its peak (a 1 m segment at
  // 1000 m/s lasts 1 ms and passed between two samples).
  const auto& snap = static_cast<const core::MinSnapReference&>(*ref);
  for (std::size_t k = 1; k < r.waypoints_W_m.size(); ++k) {
    const double segment_s = snap.waypoint_time_s(k) - snap.waypoint_time_s(k - 1);
    if (!(segment_s >= core::kShortestJudged_s))
      throw InvalidParameter(std::string(speed.key), speed.value,
                             fmt::format("the segment to waypoints_W_m[{}] would last {:.3g} s, under the {} s the "
                                         "feasibility check (sampled every {} s) can judge",
                                         k, segment_s, number_text(core::kShortestJudged_s),
                                         number_text(core::kDemandStep_s)));
  }
  check_demand(*ref, duration_s, speed, waypoints);
}

}  // namespace quadfault::faults
