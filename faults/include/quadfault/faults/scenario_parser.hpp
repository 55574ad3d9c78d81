#pragma once
// Strict YAML scenario files (yaml-cpp). Unknown or duplicate keys, wrong types, missing fields,
// non-finite or impossible values all throw ScenarioError naming file:line:column, the dotted key
// and the value. The format is documented in faults/catalog/README.md.
#include <filesystem>
#include <string_view>

#include "quadfault/faults/scenario.hpp"
#include "quadfault/faults/scenario_error.hpp"

namespace quadfault::faults {

/// Parses and validates a scenario file; throws ScenarioError.
[[nodiscard]] Scenario parse_scenario_file(const std::filesystem::path& file);
/// Parses YAML text; file_name is used in messages and as Scenario::source_file.
[[nodiscard]] Scenario parse_scenario_text(std::string_view yaml_text, std::string_view file_name);

}  // namespace quadfault::faults
