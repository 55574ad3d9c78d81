#pragma once
// Strict YAML matrix files (format: reports/matrix/README.md). Errors are faults::ScenarioError:
// "file:line:column: key 'K': value 'V': reason"; nothing is written on error.
#include <filesystem>

#include "quadfault/matrix/matrix_spec.hpp"

namespace quadfault::matrix {

/// Parses the matrix and the scenarios it names. Catalog names resolve in given_catalog when it is
/// not empty (`--catalog`: the command line wins over the file), else in the file's `catalog:`
/// folder (relative to the matrix file), else in default_catalog; spec.catalog_dir is the one used.
[[nodiscard]] MatrixSpec parse_matrix_file(const std::filesystem::path& file,
                                           const std::filesystem::path& default_catalog,
                                           const std::filesystem::path& given_catalog = {});

/// Flies every cell on `kind` instead of the file's `plant:` (`matrix run --plant`). The digest
/// changes with a plant other than the file's, so a resumed run never reuses the other plant's cells.
void choose_plant(MatrixSpec& spec, plant::PlantKind kind);

}  // namespace quadfault::matrix
