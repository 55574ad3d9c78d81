// `quadfault list`: the registered controllers, their gains, and the catalog's scenarios.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/catalog.hpp"

namespace quadfault::cli {

Action add_list_command(CLI::App& app) {
  auto what = std::make_shared<std::string>("controllers");
  CLI::App* cmd = app.add_subcommand("list", "List controllers, gain names or catalog scenarios");
  cmd->add_option("what", *what, "controllers | gains | scenarios")
      ->check(CLI::IsMember({"controllers", "gains", "scenarios"}))
      ->capture_default_str();
  return [what] {
    if (*what == "controllers")
      for (const auto& n : core::controller_names()) std::cout << n << "\n";
    else if (*what == "gains")
      for (const auto& n : core::gain_names()) std::cout << n << "\n";
    else
      for (const auto& s : faults::load_catalog(default_catalog_dir())) std::cout << s.name << "\t" << s.description << "\n";
    return kExitOk;
  };
}

}  // namespace quadfault::cli
