#pragma once
// Sweeps (issue 6): every numeric parameter of a parsed scenario by a stable dotted name, which is
// its path in the YAML file: "duration_s", "initial.position_W_m[2]", "reference.target_W_m[2]",
// "rates.link_delay_s", "faults[0].mass_kg", "faults[1].turbulence.intensity_mps",
// "metric.window_from_s". A sweep patches the parsed Scenario (not the YAML) and the result is
// validated as a parsed file would be, so a swept value that breaks a rule is an error, not a flight.
#include <string>
#include <string_view>
#include <vector>

#include "quadfault/faults/scenario.hpp"
#include "quadfault/faults/scenario_error.hpp"

namespace quadfault::faults {

/// The dotted names of every numeric value the scenario holds (absent optional values excluded).
[[nodiscard]] std::vector<std::string> parameter_names(const Scenario& scenario);
/// The value at a dotted name; throws ScenarioError for an unknown or absent name.
[[nodiscard]] double parameter(const Scenario& scenario, std::string_view name);
/// Sets the value at a dotted name (an absent optional value, e.g. "rates.link_delay_s", is
/// created) and validates the result; throws ScenarioError (and leaves scenario unchanged) for an
/// unknown name or a value that breaks a rule.
void set_parameter(Scenario& scenario, std::string_view name, double value);

}  // namespace quadfault::faults
