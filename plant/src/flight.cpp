// The multi-rate closed loop of section 5.3.1 around either plant.
//
// Per physics step k (t = k dt), in this order:
//   1. every mocap_hz: motion capture samples the true pose (plus noise and sensor perturbations),
//      the ground station updates its velocity estimate (MotionCapture);
//   2. every position_hz: the ground-station position controller steps on the latest estimate and
//      sends its AttitudeCommand over the link (delay link_delay_s + sum of extra_delay_s; lost if
//      any LinkPerturbation says so; FIFO, see CommandLink);
//   3. every attitude_hz: the vehicle takes the packets that have arrived and the on-board attitude
//      controller steps on the TRUE attitude and Euler rates (q' = W omega_B, ZYX kinematics): an
//      ideal on-board AHRS. Its rotor command is held until its next step;
//   4. every trace_decimation steps: a TraceSample of the state at t;
//   5. the VehicleCondition is reset to nominal, every VehiclePerturbation adds to it, the plant steps.
// Randomness: three std::mt19937_64 streams (sensors, link, vehicle) seeded with successive
// splitmix64 outputs of config.seed, so adding noise to one kind never shifts another kind's draws
// (within the sensors stream, motion-capture noise and every SensorPerturbation share the stream).
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <random>
#include <string>

#include "quadfault/core/nominal_model.hpp"
#include "quadfault/plant/attitude_kinematics.hpp"
#include "quadfault/plant/bullet_plant.hpp"
#include "quadfault/plant/command_link.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/motion_capture.hpp"
#include "quadfault/plant/reference_plant.hpp"
#include "quadfault/plant/rotor_model.hpp"

namespace quadfault::plant {
namespace {

/// Packets the link can hold in flight: 1.28 s of delay at 50 Hz, 30 times the nominal 0.04 s and
/// 10 times the largest delay of the catalog and matrices (0.1 s); a packet beyond it is dropped.
constexpr std::size_t kLinkCapacity = 64;

std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

struct RandomStreams {
  std::mt19937_64 sensors, link, vehicle;
  explicit RandomStreams(std::uint64_t seed)
      : sensors(splitmix64(seed)), link(splitmix64(seed)), vehicle(splitmix64(seed)) {}
};

long steps_per_tick(double physics_hz, double rate_hz) noexcept {
  return std::lround(physics_hz / rate_hz);
}

/// Why the state counts as diverged, if it does.
std::optional<std::string> divergence(const PlantState& s, const DivergenceLimits& limits) {
  if (!s.pos_W_m.allFinite() || !s.vel_W_mps.allFinite() || !s.R_WB.allFinite() ||
      !s.omega_B_radps.allFinite())
    return std::string("non-finite state");
  if (s.pos_W_m.norm() > limits.max_distance_m)
    return fmt::format("|pos| = {:.6g} m > max_distance_m = {:.6g}", s.pos_W_m.norm(), limits.max_distance_m);
  if (s.vel_W_mps.norm() > limits.max_speed_mps)
    return fmt::format("|vel| = {:.6g} m/s > max_speed_mps = {:.6g}", s.vel_W_mps.norm(), limits.max_speed_mps);
  if (s.R_WB(2, 2) < 0.0)
    return fmt::format("flipped: body Z axis points down (R_WB(2,2) = {:.6g})", s.R_WB(2, 2));
  return std::nullopt;
}

/// w of eq 18 as the plant knows it, over one physics step: the mean acceleration of the tracked
/// point, (v+ - v) / dt, minus the nominal drift F0 at the mean velocity (eq 10), minus the nominal
/// thrust acceleration of the command being executed, U1 / m along the body Z axis that the
/// commanded roll and pitch give at the true heading. Nominal = config.vehicle, which is what the
/// controllers of the registry are built with.
core::Vec3 true_disturbance(const core::VehicleParams& nominal, const core::Vec3& vel_before,
                            const core::Vec3& vel_after, double dt_s,
                            const core::AttitudeCommand& executing, double yaw_rad) noexcept {
  const core::Vec3 acc = (vel_after - vel_before) / dt_s;
  const core::Vec3 z_axis =
      rotation_from_euler(core::Vec3(executing.roll_rad, executing.pitch_rad, yaw_rad)).col(2);
  return acc - core::nominal_drift_mps2(nominal, 0.5 * (vel_before + vel_after)) -
         executing.thrust_N / nominal.mass_kg * z_axis;
}

template <class Plant>
FlightResult run(const FlightConfig& config, Plant& plant, const core::AttitudeCommand& initial_command,
                 core::PositionController& position, core::AttitudeController& attitude) {
  const LoopRates& rates = config.rates;
  const double dt_s = 1.0 / rates.physics_hz;
  const long total_steps = std::lround(config.duration_s * rates.physics_hz);
  const long mocap_every = steps_per_tick(rates.physics_hz, rates.mocap_hz);
  const long position_every = steps_per_tick(rates.physics_hz, rates.position_hz);
  const long attitude_every = steps_per_tick(rates.physics_hz, rates.attitude_hz);
  const double position_dt_s = 1.0 / rates.position_hz;
  const double attitude_dt_s = 1.0 / rates.attitude_hz;

  RandomStreams rng(config.seed);
  MotionCapture mocap(1.0 / rates.mocap_hz, config.sensors.velocity_window_samples,
                      config.sensors.mocap_pos_noise_std_m, config.sensors.mocap_att_noise_std_rad);
  CommandLink link(kLinkCapacity);
  link.reset(initial_command);
  for (const auto& p : config.vehicle_perturbations) p->reset();
  attitude.reset();

  FlightResult result;
  result.trace.reserve(static_cast<std::size_t>(total_steps / config.trace_decimation + 1));
  core::AttitudeCommand ground_command = initial_command;
  core::RotorSpeedCommand rotor_cmd{plant.state().rotor_speed_rpm};
  core::Vec3 dist_true_mps2 = core::Vec3::Zero();
  VehicleCondition condition;

  for (long k = 0;; ++k) {
    const double t_s = static_cast<double>(k) * dt_s;
    const PlantState& s = plant.state();
    const bool mocap_tick = k % mocap_every == 0, attitude_tick = k % attitude_every == 0,
               trace_tick = k % config.trace_decimation == 0;
    // Euler angles only on the ticks that read them (three inverse trig calls).
    const core::Vec3 euler_rad =
        mocap_tick || attitude_tick || trace_tick ? euler_from_rotation(s.R_WB) : core::Vec3::Zero();

    if (mocap_tick) {
      mocap.sample(t_s, s.pos_W_m, euler_rad, rng.sensors, config.sensor_perturbations);
      if (k == 0) position.reset(mocap.measurement());
    }
    if (k % position_every == 0) {
      if (!position.step(mocap.measurement(), config.reference->at(t_s), position_dt_s, ground_command)) {
        result.outcome = FlightOutcome::controller_failed;
        result.message = fmt::format("position controller '{}' failed at t = {:.6g} s", position.name(), t_s);
        result.end_time_s = t_s;
        return result;
      }
      double delay_s = rates.link_delay_s;
      bool lost = false;
      for (const auto& p : config.link_perturbations) {
        delay_s += p->extra_delay_s(t_s, rng.link);
        lost = p->lost(t_s, rng.link) || lost;
      }
      if (!lost) link.send(t_s, delay_s, ground_command);
    }
    if (attitude_tick) {
      link.deliver(t_s);
      const core::AttitudeMeasurement ahrs{euler_rad, euler_rates_from_body_rates(euler_rad, s.omega_B_radps)};
      if (!attitude.step(ahrs, link.current(), attitude_dt_s, rotor_cmd)) {
        result.outcome = FlightOutcome::controller_failed;
        result.message = fmt::format("attitude controller '{}' failed at t = {:.6g} s", attitude.name(), t_s);
        result.end_time_s = t_s;
        return result;
      }
    }
    if (trace_tick) {
      TraceSample& sample = result.trace.emplace_back();
      sample.t_s = t_s;
      sample.ref_pos_m = config.reference->at(t_s).pos_m;
      sample.pos_m = s.pos_W_m;
      sample.vel_mps = s.vel_W_mps;
      sample.euler_rad = euler_rad;
      sample.rotor_speed_rpm = s.rotor_speed_rpm;
      sample.dist_est_mps2 = position.disturbance_estimate_mps2();
      sample.dist_true_mps2 = dist_true_mps2;
      sample.command = link.current();
    }
    if (k == total_steps) break;

    condition = VehicleCondition{};
    const PerturbationContext ctx{t_s, dt_s, s.pos_W_m, s.vel_W_mps};
    for (const auto& p : config.vehicle_perturbations) p->apply(ctx, rng.vehicle, condition);
    const core::Vec3 vel_before = s.vel_W_mps;
    const bool next_is_traced = (k + 1) % config.trace_decimation == 0;
    const double yaw_before_rad = next_is_traced ? std::atan2(s.R_WB(1, 0), s.R_WB(0, 0)) : 0.0;
    plant.step(rotor_cmd.speed_rpm, condition);

    if (auto why = divergence(plant.state(), config.divergence)) {
      result.outcome = FlightOutcome::diverged;
      result.end_time_s = static_cast<double>(k + 1) * dt_s;
      result.message = fmt::format("diverged at t = {:.6g} s: {}", result.end_time_s, *why);
      return result;
    }
    if (next_is_traced)
      dist_true_mps2 = true_disturbance(config.vehicle, vel_before, plant.state().vel_W_mps, dt_s,
                                        link.current(), yaw_before_rad);
  }
  result.end_time_s = static_cast<double>(total_steps) * dt_s;
  return result;
}

}  // namespace

FlightResult fly(const FlightConfig& config, core::PositionController& position,
                 core::AttitudeController& attitude) {
  config.validate();
  PlantConfig plant_config;
  plant_config.vehicle = config.vehicle;
  plant_config.rotor = config.rotor;
  plant_config.dt_s = 1.0 / config.rates.physics_hz;
  plant_config.rotor_time_constant_s = config.rates.rotor_time_constant_s;
  plant_config.ground_enabled = config.ground_enabled;

  PlantInitialState initial;
  initial.pos_W_m = config.initial.pos_m;
  initial.yaw_rad = config.initial.yaw_rad;
  core::AttitudeCommand initial_command;
  initial_command.yaw_rad = config.initial.yaw_rad;
  if (config.initial.on_ground) {
    initial.pos_W_m.z() = kBodyHalfHeight_m;
    initial.rotor_speed_rpm.setConstant(config.rotor.min_speed_rpm);
  } else {
    const double weight_N = config.vehicle.mass_kg * config.vehicle.gravity_mps2;
    initial.rotor_speed_rpm.setConstant(
        hover_speed_rpm(config.rotor, config.vehicle.mass_kg, config.vehicle.gravity_mps2));
    initial_command.thrust_N = weight_N;
  }

  switch (config.plant) {
    case PlantKind::reference: {
      ReferencePlant plant(plant_config, initial);
      return run(config, plant, initial_command, position, attitude);
    }
    case PlantKind::bullet: break;
  }
  BulletPlant plant(plant_config, initial);
  return run(config, plant, initial_command, position, attitude);
}

}  // namespace quadfault::plant
