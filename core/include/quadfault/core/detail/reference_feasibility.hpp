#pragma once
// Can the vehicle fly a reference within its input limits? Eq 9 needs the thrust acceleration
// a_T = y_r'' - F0(y_r') (eq 10: gravity and drag at the reference velocity); its tilt from the
// vertical is atan2(|a_T,xy|, a_T,z) and the thrust m |a_T|. Sampled at a fixed step over a span.
// Internal (detail/): the trajectory readers' feasibility check.
#include <string>

#include "quadfault/core/nominal_model.hpp"
#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core {

struct ReferenceDemand {
  double peak_tilt_rad = 0.0;      ///< largest tilt a_T asks for
  double peak_tilt_at_s = 0.0;     ///< when
  double peak_acc_mps2 = 0.0;      ///< |y_r''| at that instant
  double peak_thrust_N = 0.0;      ///< largest m |a_T|
  double peak_thrust_at_s = 0.0;
  double min_thrust_acc_z_mps2 = 0.0;  ///< smallest a_T,z (<= 0: the vehicle would have to push down)
  double min_thrust_acc_z_at_s = 0.0;
  double peak_distance_m = 0.0;    ///< largest |y_r|, the distance from the origin
  double peak_distance_at_s = 0.0;
};

/// The step at which the readers sample a reference's demand.
inline constexpr double kDemandStep_s = 1e-3;
/// The shortest feature (a segment, a ramp, a period) that sampling at kDemandStep_s judges: 10
/// samples. A shorter one can fall between two samples, or put every sample on a zero of its
/// acceleration, and pass whatever it demands.
inline constexpr double kShortestJudged_s = 10.0 * kDemandStep_s;

/// The demand of ref over [from_s, to_s], sampled every step_s (both ends included).
[[nodiscard]] ReferenceDemand reference_demand(const ReferenceTrajectory& ref, double from_s, double to_s,
                                               const VehicleParams& vehicle, double step_s = kDemandStep_s);

/// Empty when the demand is within the limits; otherwise why not, naming the peak and the limit, e.g.
/// "needs a tilt of 0.62 rad (peak acceleration 7.1 m/s^2 at t = 3.2 s), beyond the tilt limit 0.5 rad
/// (5.36 m/s^2 in level flight)". The tilt limit is read as a cone (stricter than the per-angle box
/// invert_nominal clamps to, by at most the diagonal).
[[nodiscard]] std::string infeasibility(const ReferenceDemand& demand, const VehicleParams& vehicle,
                                        const InputLimits& limits);

}  // namespace quadfault::core
