#pragma once
// The scenario catalog: one YAML file per paper study (faults/catalog/). The directory is passed in
// (the CLI and tests locate it); files are listed in name order so a run is deterministic.
#include <filesystem>
#include <vector>

#include "quadfault/faults/scenario.hpp"
#include "quadfault/faults/scenario_error.hpp"

namespace quadfault::faults {

/// The *.yaml files directly in directory (not hidden ones, named .*; not .yml or .YAML ones),
/// sorted by file name; throws ScenarioError if the directory does not exist or is not one.
[[nodiscard]] std::vector<std::filesystem::path> list_catalog(const std::filesystem::path& directory);
/// Parses every file list_catalog returns; throws ScenarioError for the first bad file or for two
/// scenarios with the same name.
[[nodiscard]] std::vector<Scenario> load_catalog(const std::filesystem::path& directory);

}  // namespace quadfault::faults
