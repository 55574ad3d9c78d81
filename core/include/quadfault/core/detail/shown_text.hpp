#pragma once
// How an error message echoes text read from a file or a command line: a 50 MB value must not
// flood stderr. One rule for every reader (scenario and matrix files, trace CSV, the CLI).
// Internal (detail/): the readers' error types use it.
#include <cstddef>
#include <string>
#include <string_view>

namespace quadfault::core {

/// The longest key or value a message echoes, in bytes.
inline constexpr std::size_t kMaxShownBytes = 200;

/// text, or its first limit bytes (whole UTF-8 characters) and its length when it is longer.
[[nodiscard]] std::string shown(std::string_view text, std::size_t limit = kMaxShownBytes);

}  // namespace quadfault::core
