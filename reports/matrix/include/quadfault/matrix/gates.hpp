#pragma once
// Gates: the claims a matrix must hold for CI to pass.
#include <string>
#include <vector>

#include "quadfault/matrix/cell_result.hpp"

namespace quadfault::matrix {

struct GateResult {
  std::string name;
  bool holds = true;
  int checked = 0;                     ///< cells (threshold, no_divergence) or variants (compare) looked at
  std::vector<std::string> failures;   ///< one line per offending cell or variant, with our numbers
  std::string description;             ///< the gate in words
};

[[nodiscard]] std::vector<GateResult> evaluate_gates(const MatrixSpec& spec, const std::vector<CellResult>& results);

}  // namespace quadfault::matrix
