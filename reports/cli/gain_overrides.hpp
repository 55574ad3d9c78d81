#pragma once
// Gain overrides given on the command line as KEY=VALUE (the controller's core::GainSet names).
#include <string>
#include <vector>

#include "quadfault/core/controller_registry.hpp"

namespace quadfault::cli {

/// The registered controller's default gains with every "key=value" applied; throws UsageError
/// naming the option, the key and the value when one is malformed, unknown or out of range.
[[nodiscard]] core::GainSet gains_with_overrides(const std::string& controller,
                                                const std::vector<std::string>& overrides);

}  // namespace quadfault::cli
