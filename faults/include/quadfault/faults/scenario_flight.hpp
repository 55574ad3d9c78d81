#pragma once
// From a scenario to the plant's flight configuration.
#include <memory>

#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/faults/scenario.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {

/// The reference trajectory a ReferenceSpec describes (hold is a step from and to the same point).
[[nodiscard]] std::shared_ptr<const core::ReferenceTrajectory> make_reference(const ReferenceSpec& spec);

/// A fresh FlightConfig: the nominal vehicle and rotor curves, the scenario's rates, initial state,
/// duration, seed and reference, and new perturbation instances (no state shared between calls).
[[nodiscard]] plant::FlightConfig make_flight_config(const Scenario& scenario);

}  // namespace quadfault::faults
