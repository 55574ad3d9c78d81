#pragma once
// JUnit XML for CI systems: one test case per gate and one per cell (a cell fails when its flight
// does not complete). No timestamps or durations, so the bytes depend only on the results.
// Internal (detail/): the matrix's outputs (aggregate.cpp).
#include <string>
#include <vector>

#include "quadfault/matrix/gates.hpp"

namespace quadfault::matrix {

[[nodiscard]] std::string junit_xml(const std::string& matrix_name, const std::vector<GateResult>& gates,
                                    const std::vector<CellResult>& results);

}  // namespace quadfault::matrix
