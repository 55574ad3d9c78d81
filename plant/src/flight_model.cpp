#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "quadfault/core/fields.hpp"
#include "quadfault/core/validation.hpp"
#include "quadfault/plant/flight.hpp"
#include "flight_data.hpp"
#include "quadfault/plant/detail/motion_capture.hpp"

namespace quadfault::plant {
namespace {

/// Every loop ticks on a whole number of physics steps, so its rate must divide physics_hz.
void require_divides(std::string_view field, double rate_hz, double physics_hz) {
  core::require_positive("LoopRates", field, rate_hz);
  const double ratio = physics_hz / rate_hz;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
    core::fail_parameter("LoopRates", field, rate_hz,
                         "must divide physics_hz = " + std::to_string(physics_hz) + " a whole number of times");
}

}  // namespace

std::string_view to_string(PlantKind kind) noexcept {
  switch (kind) {
    case PlantKind::bullet: return "bullet";
    case PlantKind::reference: return "reference";
  }
  return "unknown";
}

void LoopRates::validate() const {
  core::require_positive("LoopRates", "physics_hz", physics_hz);
  require_divides("mocap_hz", mocap_hz, physics_hz);
  require_divides("position_hz", position_hz, physics_hz);
  require_divides("attitude_hz", attitude_hz, physics_hz);
  core::require_non_negative("LoopRates", "link_delay_s", link_delay_s);
  core::require_positive("LoopRates", "rotor_time_constant_s", rotor_time_constant_s);
}

bool LoopRates::ticks_within(double loop_hz, double from_s, double to_s) const noexcept {
  const double dt_s = 1.0 / physics_hz;  // as TickPlan: the loop's t = k dt_s
  const long every = std::lround(physics_hz / loop_hz);
  const auto t_of = [&](double j) { return static_cast<double>(static_cast<long>(j) * every) * dt_s; };
  double j = std::ceil(from_s / (static_cast<double>(every) * dt_s));  // the first tick at or after from_s, up to rounding
  if (j > 0.0 && t_of(j - 1.0) >= from_s) j -= 1.0;
  if (t_of(j) < from_s) j += 1.0;
  return t_of(j) < to_s;
}

void SensorParams::validate() const {
  core::require_non_negative("SensorParams", "mocap_pos_noise_std_m", mocap_pos_noise_std_m);
  core::require_non_negative("SensorParams", "mocap_att_noise_std_rad", mocap_att_noise_std_rad);
  core::require_non_negative("SensorParams", "rotor_telemetry_time_constant_s", rotor_telemetry_time_constant_s);
  if (velocity_window_samples < 2 || velocity_window_samples > kMaxVelocityWindow)
    core::fail_parameter("SensorParams", "velocity_window_samples", velocity_window_samples,
                         "must be in [2, " + std::to_string(kMaxVelocityWindow) + "]");
}

void DivergenceLimits::validate() const {
  core::require_positive("DivergenceLimits", "max_distance_m", max_distance_m);
  core::require_positive("DivergenceLimits", "max_speed_mps", max_speed_mps);
}

void CrashLimits::validate() const {
  core::require_positive("CrashLimits", "impact_speed_mps", impact_speed_mps);
}

void FlightModel::validate() const {
  vehicle.validate();
  rotor.validate();
  rates.validate();
  sensors.validate();
  divergence.validate();
  crash.validate();
  for (int i = 0; i < 3; ++i) core::require_finite("InitialState", "pos_W_m", initial.pos_W_m[i]);
  core::require_finite("InitialState", "yaw_rad", initial.yaw_rad);
  core::require_positive("FlightModel", "duration_s", duration_s);
  if (trace_decimation < 1)
    core::fail_parameter("FlightModel", "trace_decimation", trace_decimation, "must be >= 1");
  // Counted as the flight counts them (TickPlan), once the product is known to fit a long.
  const double steps = duration_s * rates.physics_hz;
  if (!(steps <= 1e15) || std::lround(steps) > kMaxPhysicsSteps)
    core::fail_parameter("FlightModel", "duration_s", duration_s,
                         fmt::format("is {:.0f} physics steps at physics_hz {}, more than the {} a flight may take", steps,
                                     core::number_text(rates.physics_hz), kMaxPhysicsSteps));
  const detail::TickPlan plan(*this);
  if (plan.trace_samples() > kMaxTraceSamples)
    core::fail_parameter("FlightModel", "trace_decimation", trace_decimation,
                         fmt::format("records {} trace samples over {} physics steps, more than the {} a trace may hold "
                                     "({} MB); record a sample every {} steps or more",
                                     plan.trace_samples(), plan.total_steps, kMaxTraceSamples,
                                     kMaxTraceSamples * static_cast<long>(sizeof(TraceSample)) / 1000000,
                                     (plan.total_steps + kMaxTraceSamples - 2) / (kMaxTraceSamples - 1)));
  if (!reference) throw core::InvalidParameter("FlightModel.reference: null, a flight needs a reference");
  for (const auto& make : vehicle_faults)
    if (!make) throw core::InvalidParameter("FlightModel.vehicle_faults: contains an empty factory");
  for (const auto& make : link_faults)
    if (!make) throw core::InvalidParameter("FlightModel.link_faults: contains an empty factory");
  for (const auto& make : sensor_faults)
    if (!make) throw core::InvalidParameter("FlightModel.sensor_faults: contains an empty factory");
}

}  // namespace quadfault::plant
