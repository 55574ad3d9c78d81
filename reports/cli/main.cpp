// quadfault: fly scenarios, run fault matrices, write reports. Exit codes: exit_codes.hpp.
#include <exception>
#include <iostream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "quadfault/faults/scenario_error.hpp"
#include "quadfault/matrix/build_info.hpp"
#include "quadfault/matrix/output_lock.hpp"
#include "quadfault/matrix/plugin_loader.hpp"
#include "quadfault/matrix/runner.hpp"

namespace {

/// The --plugin paths before the subcommand. They load before the commands parse, so that their
/// controllers are known to -c, a matrix's controllers and `list`.
std::vector<std::filesystem::path> plugin_paths(int argc, char** argv) {
  std::vector<std::filesystem::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--plugin" && i + 1 < argc) paths.emplace_back(argv[++i]);
    else if (arg.starts_with("--plugin=")) paths.emplace_back(arg.substr(9));
    else if (!arg.starts_with("-")) break;
  }
  return paths;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quadfault::cli;
  CLI::App app{"quadfault: fault-injection robustness suite for quadrotor trajectory controllers"};
  app.set_version_flag("--version", [] {
    return fmt::format("quadfault {} (source digest {})", quadfault::matrix::version(), quadfault::matrix::source_digest());
  });
  app.require_subcommand(1);
  std::vector<std::string> plugins;  // loaded by plugin_paths() before parsing; declared for --help
  // One path per --plugin (as plugin_paths() reads them): a second word is not a second plugin.
  app.add_option("--plugin", plugins, "Load controllers from a plugin (a shared library; repeatable)")
      ->allow_extra_args(false);
  try {
    quadfault::matrix::load_plugins(plugin_paths(argc, argv));
  } catch (const quadfault::matrix::PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const Action fly = add_fly_command(app);
  const Action paper = add_paper_command(app);
  const Action matrix = add_matrix_command(app);
  const Action list = add_list_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (app.got_subcommand("fly")) return fly();
    if (app.got_subcommand("paper")) return paper();
    if (app.got_subcommand("matrix")) return matrix();
    return list();
  } catch (const std::exception& e) {
    // Bad input (exit 2): a scenario or matrix file, the command line, a corrupt cell file, an
    // output that cannot be created. Anything else is an internal error (exit 3).
    const bool bad_input = dynamic_cast<const quadfault::faults::ScenarioError*>(&e) ||
                           dynamic_cast<const UsageError*>(&e) ||
                           dynamic_cast<const quadfault::matrix::CorruptCellFile*>(&e) ||
                           dynamic_cast<const quadfault::matrix::OutputUnusable*>(&e);
    std::cerr << (bad_input ? "error: " : "internal error: ") << e.what() << "\n";
    return bad_input ? kExitBadInput : kExitInternalError;
  } catch (...) {
    // A plugin's code may throw anything (an int): an internal error, never an abort.
    std::cerr << "internal error: an exception that is not a std::exception (from a plugin?)\n";
    return kExitInternalError;
  }
}
