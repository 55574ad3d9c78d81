#pragma once
// The rules for the names a user types and the suite writes into file names and tables: a
// controller's (registered, or a matrix's variant), a scenario's, a gain's.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace quadfault::core {

/// The longest scenario or controller name: names are parts of cell file names, which the file
/// system limits to 255 bytes.
inline constexpr std::size_t kMaxNameBytes = 64;

/// Why name cannot name a scenario or a controller (empty, a character outside a-z, 0-9, '-' and
/// '_', longer than kMaxNameBytes), or nothing when it can.
[[nodiscard]] std::optional<std::string> name_problem(std::string_view name);

/// Why name cannot name a gain (`-g NAME=VALUE` and a YAML key spell it, a table prints it: it is
/// non-empty printable ASCII without spaces or '='), or nothing when it can.
[[nodiscard]] std::optional<std::string> gain_name_problem(std::string_view name);

}  // namespace quadfault::core
