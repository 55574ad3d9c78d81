#include "quadfault/faults/scenario_flight.hpp"

#include "quadfault/core/hover_reference.hpp"
#include "quadfault/faults/detail/overloaded.hpp"

namespace quadfault::faults {

std::shared_ptr<const core::ReferenceTrajectory> make_reference(const ReferenceSpec& spec) {
  using ReferencePtr = std::shared_ptr<const core::ReferenceTrajectory>;
  return std::visit(
      Overloaded{
          [](const StepReferenceSpec& r) -> ReferencePtr {
            return std::make_shared<core::StepReference>(r.start_W_m, r.target_W_m, r.time_s, r.yaw_rad);
          },
          [](const RampReferenceSpec& r) -> ReferencePtr {
            return std::make_shared<core::RampReference>(r.start_W_m, r.target_W_m, r.start_s, r.speed_mps,
                                                         r.yaw_rad);
          },
          [](const VelocityReferenceSpec& r) -> ReferencePtr {
            return std::make_shared<core::VelocityReference>(r.start_W_m, r.velocity_W_mps, r.start_s,
                                                             r.yaw_rad);
          },
          [](const HoldReferenceSpec& r) -> ReferencePtr {
            return std::make_shared<core::HoverReference>(r.position_W_m, r.yaw_rad);
          },
          [](const auto& trajectory) -> ReferencePtr { return make_trajectory(trajectory); },
      },
      spec);
}

plant::LoopRates make_loop_rates(const RatesSpec& spec) {
  plant::LoopRates rates;
  rates.physics_hz = spec.physics_hz.value_or(rates.physics_hz);
  rates.mocap_hz = spec.mocap_hz.value_or(rates.mocap_hz);
  rates.position_hz = spec.position_hz.value_or(rates.position_hz);
  rates.attitude_hz = spec.attitude_hz.value_or(rates.attitude_hz);
  rates.link_delay_s = spec.link_delay_s.value_or(rates.link_delay_s);
  rates.rotor_time_constant_s = spec.rotor_time_constant_s.value_or(rates.rotor_time_constant_s);
  return rates;
}

plant::FlightModel make_flight_model(const Scenario& scenario) {
  plant::FlightModel model;
  model.rates = make_loop_rates(scenario.rates);
  model.initial.pos_W_m = scenario.initial.position_W_m;
  model.initial.yaw_rad = scenario.initial.yaw_rad;
  model.initial.on_ground = scenario.initial.on_ground;
  model.duration_s = scenario.duration_s;
  model.seed = scenario.seed;
  if (scenario.crash) model.crash.impact_speed_mps = scenario.crash->impact_speed_mps;
  if (scenario.sensors)
    model.sensors.rotor_telemetry_time_constant_s = scenario.sensors->rotor_telemetry_time_constant_s;
  model.reference = make_reference(scenario.reference);
  for (const FaultSpec& fault : scenario.faults) install(fault, model);
  return model;
}

}  // namespace quadfault::faults
