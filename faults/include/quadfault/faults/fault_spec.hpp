#pragma once
// Every fault type, as the parameters a scenario names (the "type:" key picks the alternative).
#include <string>
#include <variant>
#include <vector>

#include "quadfault/faults/fault_types.hpp"
#include "quadfault/faults/detail/typed_variant.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {

/// One fault of a scenario: the parameters of one registered type (the "type:" key picks the
/// alternative). A fault type registers with one line in faults/CMakeLists.txt
/// (QUADFAULT_FAULT_TYPES), which generates fault_types.hpp; the type itself is a parameter struct
/// with its YAML name (kType), a one-line summary of its physics (kSummary), a one-line YAML
/// example (kExample), its fields (visit), validate(double duration_s) const and the perturbation a
/// flight makes of it (Perturbation, constructed from the struct); fault_params.hpp's concepts check
/// each part for every registered type.
using FaultSpec = FaultTypes;

/// Adds spec's perturbation factory to the matching list of model.
void install(const FaultSpec& spec, plant::FlightModel& model);

}  // namespace quadfault::faults
