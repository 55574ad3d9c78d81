#pragma once
// From a scenario to the plant's flight model.
#include <memory>

#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/faults/scenario.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {

/// The reference trajectory a ReferenceSpec describes (hold is a step from and to the same point).
[[nodiscard]] std::shared_ptr<const core::ReferenceTrajectory> make_reference(const ReferenceSpec& spec);

/// The plant's loop rates with the scenario's overrides (RatesSpec) applied.
[[nodiscard]] plant::LoopRates make_loop_rates(const RatesSpec& spec);

/// The scenario's FlightModel: the nominal vehicle and rotor curves, the scenario's rates, initial
/// state, duration, seed and reference, and one perturbation factory per fault (in file order).
[[nodiscard]] plant::FlightModel make_flight_model(const Scenario& scenario);

}  // namespace quadfault::faults
