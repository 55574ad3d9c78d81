// The checks CLI11 runs on option values at parse time (commands.hpp).
#include <fmt/format.h>

#include "commands.hpp"
#include "quadfault/core/controller_registry.hpp"

namespace quadfault::cli {

CLI::Validator registered_controller() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        if (core::is_registered(name)) return "";
        return fmt::format("unknown controller '{}' (known: {})", name, fmt::join(core::controller_names(), ", "));
      },
      "CONTROLLER", "registered controller");
}

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& text) -> std::string { return text.empty() ? "an empty value" : ""; }, "",
                        "non-empty");
}

}  // namespace quadfault::cli
