#pragma once
// A flight's trace as CSV: one header row, then one row per TraceSample.
#include <ostream>

#include "quadfault/plant/trace.hpp"

namespace quadfault::plant {

/// Columns: t_s, ref_{x,y,z}_m, {x,y,z}_m, v{x,y,z}_mps, {roll,pitch,yaw}_rad, rotor{1..4}_rpm,
/// west_{x,y,z}_mps2 (observer), w_{x,y,z}_mps2 (true, eq 18), cmd_{roll,pitch,yaw}_rad, cmd_thrust_N.
/// Numbers in the shortest form that reads back to the same double (fmt's "{}", locale-independent),
/// so the output is byte-stable for a given trace.
void write_trace_csv(std::ostream& out, const FlightResult& result);

}  // namespace quadfault::plant
