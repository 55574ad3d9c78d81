#include "flight_data.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadfault::plant::detail {
namespace {

/// Packets the link can hold in flight: 1.28 s of delay at 50 Hz, 30 times the nominal 0.04 s and
/// 10 times the largest delay of the catalog and matrices (0.1 s); a packet beyond it is dropped.
constexpr std::size_t kLinkCapacity = 64;

/// kLinkCapacity, or fewer where fewer can be in flight: without a link fault every packet has the
/// delay link_delay_s, and fixed_delay_capacity() is at least the packets then held at once (a ring
/// of 4 for the 3 held at the nominal 0.04 s; the ring of 64 is 9 KiB of each flight's heap). So a
/// ring below 64 never fills, and one of 64 is the ring of before: every flight drops the packets it
/// dropped before. A link fault's extra delay has no bound the plant knows (a plugin's may be
/// anything): kLinkCapacity.
std::size_t link_capacity(const FlightModel& model) noexcept {
  if (!model.link_faults.empty()) return kLinkCapacity;
  const LoopRates& rates = model.rates;  // a packet per position step, delivered at each attitude step
  return std::min(kLinkCapacity, fixed_delay_capacity(rates.link_delay_s, 1.0 / rates.position_hz, 1.0 / rates.attitude_hz));
}

std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

long steps_per_tick(double physics_hz, double rate_hz) noexcept { return std::lround(physics_hz / rate_hz); }

template <class Perturbation>
std::vector<std::unique_ptr<Perturbation>> instances(const std::vector<PerturbationFactory<Perturbation>>& factories) {
  std::vector<std::unique_ptr<Perturbation>> out;
  out.reserve(factories.size());
  for (const auto& make : factories) {
    out.push_back(make());
    if (!out.back()) throw std::logic_error("FlightModel: a fault's factory made no perturbation");
  }
  return out;
}

}  // namespace

RandomStreams::RandomStreams(std::uint64_t seed)
    : sensors(splitmix64(seed)), link(splitmix64(seed)), vehicle(splitmix64(seed)), imu(splitmix64(seed)) {}

TickPlan::TickPlan(const FlightModel& model) noexcept
    : dt_s(1.0 / model.rates.physics_hz),
      total_steps(std::lround(model.duration_s * model.rates.physics_hz)),
      mocap_every(steps_per_tick(model.rates.physics_hz, model.rates.mocap_hz)),
      position_every(steps_per_tick(model.rates.physics_hz, model.rates.position_hz)),
      attitude_every(steps_per_tick(model.rates.physics_hz, model.rates.attitude_hz)),
      trace_every(model.trace_decimation),
      position_dt_s(1.0 / model.rates.position_hz),
      attitude_dt_s(1.0 / model.rates.attitude_hz) {}

FlightData::FlightData(const FlightModel& model, const core::AttitudeCommand& initial_command,
                       const core::Vec4& initial_rotor_speed_rpm)
    : rng(model.seed),
      vehicle_perturbations(instances(model.vehicle_faults)),
      link_perturbations(instances(model.link_faults)),
      sensor_perturbations(instances(model.sensor_faults)),
      mocap(1.0 / model.rates.mocap_hz, model.sensors.velocity_window_samples,
            model.sensors.mocap_pos_noise_std_m, model.sensors.mocap_att_noise_std_rad),
      link(link_capacity(model)),
      ground_command(initial_command),
      rotor_cmd{initial_rotor_speed_rpm},
      telemetry(model.sensors.rotor_telemetry_time_constant_s, 1.0 / model.rates.physics_hz,
                initial_rotor_speed_rpm) {
  link.reset(initial_command);
  result.trace.reserve(static_cast<std::size_t>(TickPlan(model).trace_samples()));
}

}  // namespace quadfault::plant::detail
