#pragma once
// A flight's trace as CSV: one header row, then one row per TraceSample.
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "quadfault/plant/trace.hpp"

namespace quadfault::plant {

/// Columns: t_s, ref_{x,y,z}_m, {x,y,z}_m, v{x,y,z}_mps, {roll,pitch,yaw}_rad, rotor{1..4}_rpm,
/// west_{x,y,z}_mps2 (observer), w_{x,y,z}_mps2 (true, eq 18), cmd_{roll,pitch,yaw}_rad, cmd_thrust_N,
/// mocap_age_s (age of the ground station's motion-capture sample; grows through a dropout).
/// Numbers in the shortest form that reads back to the same double (fmt's "{}", locale-independent),
/// so the output is byte-stable for a given trace.
void write_trace_csv(std::ostream& out, const FlightResult& result);

/// A malformed trace file. what() is "source:line: field 'F' (column C): value 'V': reason" (the
/// value echoed through core::shown), or without the field part when the line as a whole is wrong.
class TraceCsvError : public std::runtime_error {
 public:
  TraceCsvError(const std::string& source, int line, std::string field, int column, const std::string& value,
                const std::string& reason);
  [[nodiscard]] int line() const noexcept { return line_; }            ///< 1-based; the header is line 1
  [[nodiscard]] const std::string& field() const noexcept { return field_; }  ///< column name, or empty
 private:
  int line_;
  std::string field_;
};

/// The inverse of write_trace_csv: the samples of a trace CSV (outcome and message are not in the
/// file; the result says completed with end_time_s the last sample's time). Throws TraceCsvError on
/// a file write_trace_csv cannot have written: another header, a row without its line end (a
/// truncated file), a field that is not a number, too few or too many fields, a time that is not
/// finite or not after the previous row's.
[[nodiscard]] FlightResult read_trace_csv(std::istream& in, const std::string& source);

}  // namespace quadfault::plant
