#pragma once
// A flight's trace as CSV: one header row, then one row per TraceSample.
#include <istream>
#include <ostream>
#include <string>

#include "quadfault/plant/trace.hpp"

namespace quadfault::plant {

/// Columns: t_s, ref_{x,y,z}_m, {x,y,z}_m, v{x,y,z}_mps, {roll,pitch,yaw}_rad, rotor{1..4}_rpm,
/// west_{x,y,z}_mps2 (observer), w_{x,y,z}_mps2 (true, eq 18), cmd_{roll,pitch,yaw}_rad, cmd_thrust_N.
/// Numbers in the shortest form that reads back to the same double (fmt's "{}", locale-independent),
/// so the output is byte-stable for a given trace.
void write_trace_csv(std::ostream& out, const FlightResult& result);

/// The inverse of write_trace_csv: the samples of a trace CSV (outcome and message are not in the
/// file; the result says completed with end_time_s the last sample's time). Throws
/// std::runtime_error naming source, the line and the column on a malformed file.
[[nodiscard]] FlightResult read_trace_csv(std::istream& in, const std::string& source);

}  // namespace quadfault::plant
