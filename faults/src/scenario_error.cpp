#include "quadfault/faults/scenario_error.hpp"

#include <fmt/format.h>

namespace quadfault::faults {

namespace {
std::string format(const std::string& file, const std::optional<SourcePosition>& position,
                   const std::string& key, const std::string& value, const std::string& reason) {
  const std::string where =
      position ? fmt::format("{}:{}:{}", file, position->line, position->column) : file;
  // An error of the whole file (it cannot be read, its YAML is broken) has no key and no value.
  if (key.empty() && value.empty()) return fmt::format("{}: {}", shown(where), shown(reason, 4 * kMaxShownBytes));
  return fmt::format("{}: key '{}': value '{}': {}", shown(where), shown(key), shown(value),
                     shown(reason, 4 * kMaxShownBytes));
}
}  // namespace

ScenarioError::ScenarioError(std::string file, std::optional<SourcePosition> position, std::string key,
                             std::string value, std::string reason)
    : std::runtime_error(format(file, position, key, value, reason)),
      file_(std::move(file)), position_(position), key_(std::move(key)), value_(std::move(value)),
      reason_(std::move(reason)) {}

}  // namespace quadfault::faults
