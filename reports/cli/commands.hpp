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

/// The catalog directory built into the binary (the source tree's faults/catalog).
const char* default_catalog_dir() noexcept;

}  // namespace quadfault::cli
