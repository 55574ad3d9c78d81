#pragma once
// Fault and scenario sections name their fields through core's field mechanism
// (quadfault/core/fields.hpp: the visitor protocol, Need, FieldDoc), as controller gains do: the
// parser (faults/src/scenario_parser.cpp), the sweep setter (scenario_parameters.hpp) and the
// parameter listing are its visitors.
#include "quadfault/core/fields.hpp"

namespace quadfault::faults {

using core::FieldDoc;
using core::Need;
using core::Range;

}  // namespace quadfault::faults
