#pragma once
// Flies one cell. Never throws: a cell whose setup or flight fails is a result with outcome
// "error" and the message, so one bad cell leaves the others unaffected.
#include "quadfault/matrix/cell_result.hpp"
#include "quadfault/plant/trace.hpp"

namespace quadfault::matrix {

struct CellRun {
  CellResult result;
  plant::FlightResult flight;  ///< empty trace when the cell failed before flying
};

[[nodiscard]] CellRun run_cell(const Cell& cell, const std::string& digest) noexcept;

}  // namespace quadfault::matrix
