#pragma once
// Synthetic flights with known answers for the reports tests: closed-form responses sampled on a
// uniform grid t_k = k dt, on one axis (the other axes stay at zero).
#include <cmath>
#include <functional>

#include "quadfault/faults/metric_spec.hpp"
#include "quadfault/plant/trace.hpp"

namespace quadfault::reports::testing {

using Signal = std::function<double(double t_s)>;

/// Judges the steady state over the last length_s of a flight, whatever its length: the window's end
/// lies past every synthetic flight, so MetricSpec::window_end slides it back to the last sample (as
/// for a flight that ends early).
inline void judge_last_seconds(faults::MetricSpec& spec, double length_s = 2.0) {
  constexpr double kPastEveryFlight_s = 1.0e6;
  spec.window_to_s = kPastEveryFlight_s;
  spec.window_from_s = kPastEveryFlight_s - length_s;
}

/// Samples y (position) and r (reference) on `axis` at t_k = k dt for k = 0..round(duration/dt).
inline plant::FlightResult sampled_flight(double duration_s, double dt_s, int axis, const Signal& y, const Signal& r,
                                          const Signal& dist_est = {}, const Signal& dist_true = {}) {
  plant::FlightResult flight;
  const auto count = static_cast<long>(std::lround(duration_s / dt_s));
  for (long k = 0; k <= count; ++k) {
    plant::TraceSample s;
    s.t_s = static_cast<double>(k) * dt_s;
    s.pos_W_m[axis] = y(s.t_s);
    s.ref_pos_W_m[axis] = r(s.t_s);
    if (dist_est) s.dist_est_W_mps2[axis] = dist_est(s.t_s);
    if (dist_true) s.dist_true_W_mps2[axis] = dist_true(s.t_s);
    flight.trace.push_back(s);
  }
  flight.end_time_s = flight.trace.back().t_s;
  return flight;
}

/// sampled_flight with the velocity on `axis` sampled from v as well; the position y and reference r
/// are then decoys that metrics of the velocity quantity must ignore.
inline plant::FlightResult sampled_velocity_flight(double duration_s, double dt_s, int axis, const Signal& v, const Signal& y,
                                                   const Signal& r) {
  plant::FlightResult flight = sampled_flight(duration_s, dt_s, axis, y, r);
  for (plant::TraceSample& s : flight.trace) s.vel_W_mps[axis] = v(s.t_s);
  return flight;
}

/// A step reference from initial_m to target_m at step_time_s (target from step_time_s on).
inline Signal step_reference(double step_time_s, double initial_m, double target_m) {
  return [=](double t_s) { return t_s < step_time_s ? initial_m : target_m; };
}

/// First-order approach: initial_m + (target_m - initial_m) * A * (1 - exp(-(t - t0) / tau)) after t0.
inline Signal exponential_approach(double step_time_s, double initial_m, double target_m, double tau_s,
                                   double final_fraction = 1.0) {
  return [=](double t_s) {
    if (t_s < step_time_s) return initial_m;
    return initial_m + (target_m - initial_m) * final_fraction * (1.0 - std::exp(-(t_s - step_time_s) / tau_s));
  };
}

/// Underdamped second-order step response (damping zeta, natural frequency wn_radps) after t0.
inline Signal second_order_step(double step_time_s, double initial_m, double target_m, double zeta, double wn_radps) {
  return [=](double t_s) {
    if (t_s < step_time_s) return initial_m;
    const double x = t_s - step_time_s;
    const double root = std::sqrt(1.0 - zeta * zeta);
    const double wd = wn_radps * root;
    const double h = std::exp(-zeta * wn_radps * x) * (std::cos(wd * x) + zeta / root * std::sin(wd * x));
    return initial_m + (target_m - initial_m) * (1.0 - h);
  };
}

}  // namespace quadfault::reports::testing
