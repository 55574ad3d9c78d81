#pragma once
// Loading run-time plugins (quadfault/matrix/plugin.hpp says how to write one). Every failure is a
// PluginError naming the file and what is wrong: no such file, not a regular file, not a shared
// library of this build's kind, a truncated one (a loadable segment past the file's end: mapping it
// would crash), one whose symbols do not resolve, no entry point, another quadfault's build stamp,
// a registration that throws (a name already registered, for instance), a controller whose factory
// throws with its default gains.
// After a PluginError the registry may hold part of that plugin's controllers: stop (the CLI exits 2).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadfault::matrix {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedPlugin {
  std::filesystem::path file;            ///< canonical path
  std::string sha256;                    ///< of the file's bytes (a matrix's resume digest includes it)
  std::vector<std::string> controllers;  ///< the names it registered
};

/// Loads the plugin and registers its controllers; loading a file that is already loaded (same
/// canonical path, or the same bytes: a hard link or a copy) returns its record again. Throws PluginError. Not thread-safe: load plugins
/// before flying.
LoadedPlugin load_plugin(const std::filesystem::path& file);
/// Loads each in order (what `--plugin` and a matrix's `plugins:` do, and the benchmarks may call).
void load_plugins(const std::vector<std::filesystem::path>& files);
/// Every plugin loaded so far, in load order.
[[nodiscard]] const std::vector<LoadedPlugin>& loaded_plugins() noexcept;

}  // namespace quadfault::matrix
