#pragma once
// Expansion of a matrix into cells with stable ids.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quadfault/matrix/matrix_spec.hpp"

namespace quadfault::matrix {

/// One flight of the matrix: a scenario (patched at a sweep point), a controller variant, a seed.
struct Cell {
  std::size_t index = 0;        ///< position in expansion order
  std::string id;               ///< stable, file-name safe: "<scenario>~<controller>[~<parameter>=<value>][~s<seed>][~plant=reference]" (the seed when the matrix lists seeds, the plant when not bullet)
  std::string variant_id;       ///< the id without the controller part: cells of one variant are compared
  std::string scenario;         ///< scenario name
  std::string controller;       ///< variant name
  std::optional<std::string> parameter;  ///< the swept parameter, for sweep points
  double value = 0.0;           ///< the swept value (sweep points only)
  std::uint64_t seed = 1;
  plant::PlantKind plant = plant::PlantKind::bullet;
  bool has_paper = false;       ///< the scenario carries the paper's figures
  bool paired = false;          ///< also fly the scenario without its faults (MatrixSpec::paired)
  faults::Scenario flown;       ///< the scenario as flown (sweep value and seed applied)
  const ControllerVariant* variant = nullptr;
};

/// The most cells a matrix may have: 100x the largest CI matrix (failures.yaml, 1008 cells), and
/// about 230 MB for the cell list at the ~2.3 KB a listed cell takes, so a matrix at the cap still
/// runs on a CI machine; a larger one ran out of memory (std::bad_alloc) before flying a cell.
inline constexpr std::size_t kMaxCells = 100000;

/// The factors of a matrix's cell count, computed without making the cells.
struct CellCount {
  std::size_t points = 0;       ///< scenario points: each scenario's sweep values, or its nominal point
  std::size_t seeds = 0;        ///< the matrix's seeds, or 1 (each scenario's own)
  std::size_t controllers = 0;
  std::optional<std::size_t> cells;  ///< points x seeds x controllers; none when it overflows std::size_t
};
[[nodiscard]] CellCount count_cells(const MatrixSpec& spec);

/// Cells in a deterministic order: scenarios (file order) x points (nominal, or each sweep that
/// applies, each value in file order) x seeds x controllers. Throws faults::ScenarioError when a
/// sweep names a parameter a scenario lacks or a value the scenario rejects.
[[nodiscard]] std::vector<Cell> expand(const MatrixSpec& spec);

/// "faults[0].mass_kg" -> "faults_0_.mass_kg": every character outside [A-Za-z0-9._=~-] becomes '_'.
[[nodiscard]] std::string file_safe(const std::string& text);

}  // namespace quadfault::matrix
