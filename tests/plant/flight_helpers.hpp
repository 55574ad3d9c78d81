#pragma once
// Helpers shared by the plant flight tests: a step flight of a registered controller.
#include <memory>
#include <string_view>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::plant::testing {

/// Hover at (0, 0, 1) m, a step of `step_m` at t = 1 s, as in the paper's Fig 7 studies.
inline FlightModel step_flight(const core::Vec3& step_m, double duration_s) {
  FlightModel config;
  config.duration_s = duration_s;
  config.trace_decimation = 10;
  const core::Vec3 start_W_m = config.initial.pos_W_m;
  config.reference = std::make_shared<core::StepReference>(start_W_m, start_W_m + step_m, 1.0);
  return config;
}

/// Flies config with the registered controller `name` (default gains, nominal = config.vehicle).
inline FlightResult fly_with(const FlightModel& config, std::string_view name) {
  core::ControllerPair pair = core::make_controller(name, core::default_gains(name), config.vehicle);
  return fly(config, *pair.position, *pair.attitude);
}

/// Time after which |pos - target| stays within band_m on `axis`, or -1 if it never settles.
inline double settling_time_s(const FlightResult& result, int axis, double target, double band_m) {
  double settled_since = -1.0;
  for (const TraceSample& s : result.trace) {
    if (std::abs(s.pos_W_m[axis] - target) <= band_m) {
      if (settled_since < 0.0) settled_since = s.t_s;
    } else {
      settled_since = -1.0;
    }
  }
  return settled_since;
}

}  // namespace quadfault::plant::testing
