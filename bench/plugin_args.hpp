#pragma once
// `--plugin PATH.so` (repeatable, also `--plugin=PATH.so`) for the benchmark binaries that iterate
// the controller registry (controller_bench's BM_Registered, controller_latency): the plugins'
// controllers are registered before the benchmarks are, and so are timed like the tree's.
#include <filesystem>
#include <vector>

namespace quadfault::bench {

/// Removes every --plugin argument from argv (so that Google Benchmark or CLI11 never sees it) and
/// returns the paths in order; argc is updated.
[[nodiscard]] std::vector<std::filesystem::path> take_plugin_args(int& argc, char** argv);

/// take_plugin_args, then loads them (quadfault::matrix::load_plugins). Returns false after
/// printing the loader's message to stderr when one fails (the caller exits 2).
[[nodiscard]] bool load_plugin_args(int& argc, char** argv);

}  // namespace quadfault::bench
