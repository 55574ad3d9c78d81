#include "flight_data.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadfault::plant::detail {
namespace {

/// The most packets a link buffer holds, whatever the delays: 2^20 packets (144 MiB). Packets
/// beyond it are dropped and counted in the flight's message (CommandLink::dropped).
constexpr std::size_t kMaxLinkPackets = std::size_t{1} << 20;

/// A buffer no packet waits for: every packet is sent at most link_delay_s plus the sum of the link
/// faults' max_extra_delay_s before it arrives, so fixed_delay_capacity() of that bound holds all
/// in flight at once (4 for the nominal 0.04 s at 50 Hz); never more than the flight sends, nor
/// kMaxLinkPackets. A buffer that never fills delivers what any larger one does.
std::size_t link_capacity(const FlightModel& model, const std::vector<std::unique_ptr<LinkPerturbation>>& faults) noexcept {
  const LoopRates& rates = model.rates;  // a packet per position step, delivered at each attitude step
  double longest_delay_s = rates.link_delay_s;
  for (const auto& fault : faults) longest_delay_s += fault->max_extra_delay_s();
  const double sends = std::floor(model.duration_s * rates.position_hz) + 2.0;
  const std::size_t most_sent = sends < static_cast<double>(kMaxLinkPackets) ? static_cast<std::size_t>(sends) : kMaxLinkPackets;
  return std::min({fixed_delay_capacity(longest_delay_s, 1.0 / rates.position_hz, 1.0 / rates.attitude_hz), most_sent,
                   kMaxLinkPackets});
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
      link(link_capacity(model, link_perturbations)),
      ground_command(initial_command),
      rotor_cmd{initial_rotor_speed_rpm},
      telemetry(model.sensors.rotor_telemetry_time_constant_s, 1.0 / model.rates.physics_hz,
                initial_rotor_speed_rpm) {
  link.reset(initial_command);
  result.trace.reserve(static_cast<std::size_t>(TickPlan(model).trace_samples()));
}

}  // namespace quadfault::plant::detail
