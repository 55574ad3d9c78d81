#pragma once
// The subcommands of the quadfault CLI; each registers its options on the app and returns the
// action to run when it is chosen.
#include <functional>

#include <CLI/CLI.hpp>

namespace quadfault::cli {

using Action = std::function<int()>;

Action add_fly_command(CLI::App& app);
Action add_paper_command(CLI::App& app);
Action add_matrix_command(CLI::App& app);
Action add_list_command(CLI::App& app);

/// Checks at parse time (so that run-time registrations count) that a name is a registered controller.
CLI::Validator registered_controller();
/// Refuses an empty value (`--seed ""` would otherwise mean "not given").
CLI::Validator non_empty();

/// The scenario catalog and the paper matrix: P/share/quadfault/... beside an installed binary
/// P/bin/quadfault, else the source tree's faults/catalog and reports/matrices/paper.yaml.
const char* default_catalog_dir() noexcept;
const char* paper_matrix_file() noexcept;

}  // namespace quadfault::cli
