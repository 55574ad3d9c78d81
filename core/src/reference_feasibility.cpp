#include "quadfault/core/detail/reference_feasibility.hpp"

#include <cmath>
#include <cstdio>

namespace quadfault::core {

ReferenceDemand reference_demand(const ReferenceTrajectory& ref, double from_s, double to_s,
                                 const VehicleParams& vehicle, double step_s) {
  ReferenceDemand d;
  d.min_thrust_acc_z_mps2 = INFINITY;
  const auto samples = static_cast<long>(std::ceil((to_s - from_s) / step_s));
  for (long i = 0; i <= samples; ++i) {
    const double t_s = i == samples ? to_s : from_s + static_cast<double>(i) * step_s;
    const Reference r = ref.at(t_s);
    const Vec3 thrust_acc = r.acc_W_mps2 - nominal_drift_W_mps2(vehicle, r.vel_W_mps);
    const double tilt_rad = std::atan2(thrust_acc.head<2>().norm(), thrust_acc.z());
    if (tilt_rad > d.peak_tilt_rad) {
      d.peak_tilt_rad = tilt_rad;
      d.peak_tilt_at_s = t_s;
      d.peak_acc_mps2 = r.acc_W_mps2.norm();
    }
    const double thrust_N = vehicle.mass_kg * thrust_acc.norm();
    if (thrust_N > d.peak_thrust_N) {
      d.peak_thrust_N = thrust_N;
      d.peak_thrust_at_s = t_s;
    }
    if (thrust_acc.z() < d.min_thrust_acc_z_mps2) {
      d.min_thrust_acc_z_mps2 = thrust_acc.z();
      d.min_thrust_acc_z_at_s = t_s;
    }
    const double distance_m = r.pos_W_m.stableNorm();  // no overflow of the squares for a far reference
    if (std::isnan(distance_m) || distance_m > d.peak_distance_m) {  // a NaN is kept: no later sample beats it
      d.peak_distance_m = distance_m;
      d.peak_distance_at_s = t_s;
    }
  }
  return d;
}

namespace {
template <class... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}
}  // namespace

std::string infeasibility(const ReferenceDemand& d, const VehicleParams& vehicle, const InputLimits& limits) {
  if (!(d.min_thrust_acc_z_mps2 > 0.0))
    return format("needs a downward thrust (vertical thrust acceleration %.3g m/s^2 at t = %.3f s)",
                  d.min_thrust_acc_z_mps2, d.min_thrust_acc_z_at_s);
  if (d.peak_tilt_rad > limits.max_tilt_rad)
    return format("needs a tilt of %.3g rad (peak acceleration %.3g m/s^2 at t = %.3f s), beyond the "
                  "tilt limit %.3g rad (%.3g m/s^2 in level flight)",
                  d.peak_tilt_rad, d.peak_acc_mps2, d.peak_tilt_at_s, limits.max_tilt_rad,
                  vehicle.gravity_mps2 * std::tan(limits.max_tilt_rad));
  if (d.peak_thrust_N > limits.max_thrust_N)
    return format("needs a thrust of %.3g N at t = %.3f s, beyond the thrust limit %.3g N", d.peak_thrust_N,
                  d.peak_thrust_at_s, limits.max_thrust_N);
  return {};
}

}  // namespace quadfault::core
