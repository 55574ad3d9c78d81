#pragma once
// What one flight of a FlightModel changes, made fresh by fly() so the model is never touched: the
// perturbation instances, the random streams, the ground station's motion-capture history, the
// link buffer, the commands in flight between the loops, and the trace.
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "quadfault/core/types.hpp"
#include "quadfault/plant/detail/command_link.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/detail/motion_capture.hpp"
#include "quadfault/plant/perturbation.hpp"
#include "quadfault/plant/detail/rotor_telemetry.hpp"
#include "quadfault/plant/trace.hpp"

namespace quadfault::plant::detail {

/// Four std::mt19937_64 streams seeded with successive splitmix64 outputs of the flight's seed, so
/// adding noise to one kind never shifts another kind's draws (within the sensors stream,
/// motion-capture noise and every SensorPerturbation's perturb share the stream; the on-board
/// errors, perturb_onboard, draw from imu, seeded last so the first three are as they always were).
struct RandomStreams {
  std::mt19937_64 sensors, link, vehicle, imu;
  explicit RandomStreams(std::uint64_t seed);
};

/// When each loop ticks, in physics steps, and the steps' lengths (from LoopRates).
struct TickPlan {
  double dt_s;             ///< physics step
  long total_steps;        ///< duration_s / dt_s
  long mocap_every;        ///< physics steps per motion-capture sample
  long position_every;     ///< per position-controller step (and radio packet)
  long attitude_every;     ///< per attitude-controller step
  long trace_every;        ///< per trace sample
  double position_dt_s;    ///< 1 / position_hz
  double attitude_dt_s;    ///< 1 / attitude_hz
  explicit TickPlan(const FlightModel& model) noexcept;
  /// Samples the trace records: steps 0, trace_every, ... up to total_steps.
  [[nodiscard]] long trace_samples() const noexcept { return total_steps / trace_every + 1; }
};

struct FlightData {
  /// initial_command: what the vehicle holds until the first packet arrives (and what the ground
  /// station last sent); initial_rotor_speed_rpm: the rotor command until the first attitude step.
  FlightData(const FlightModel& model, const core::AttitudeCommand& initial_command,
             const core::Vec4& initial_rotor_speed_rpm);

  RandomStreams rng;
  std::vector<std::unique_ptr<VehiclePerturbation>> vehicle_perturbations;
  std::vector<std::unique_ptr<LinkPerturbation>> link_perturbations;
  std::vector<std::unique_ptr<SensorPerturbation>> sensor_perturbations;
  MotionCapture mocap;
  CommandLink link;
  core::AttitudeCommand ground_command;          ///< the ground station's latest command
  core::RotorSpeedCommand rotor_cmd;             ///< held between attitude steps
  RotorTelemetry telemetry;                      ///< the rotor speeds the vehicle measures
  core::Vec3 dist_true_W_mps2 = core::Vec3::Zero(); ///< eq 18's w over the last physics step
  VehicleCondition condition;                    ///< what the faults make of the vehicle this step
  FlightResult result;
};

}  // namespace quadfault::plant::detail
