#pragma once
// How an error message echoes text read from a file or a command line: a 50 MB value must not
// flood stderr, nor a control character act on the terminal. One rule for every reader (scenario
// and matrix files, trace CSV, the CLI).
// Internal (detail/): the readers' error types use it.
#include <cstddef>
#include <string>
#include <string_view>

namespace quadfault::core {

/// The longest key or value a message echoes, in bytes.
inline constexpr std::size_t kMaxShownBytes = 200;

/// A C0 control character or DEL: it would act on a terminal and is not allowed in XML 1.0 (but tab, LF, CR).
[[nodiscard]] constexpr bool is_control_character(char c) noexcept {
  return static_cast<unsigned char>(c) < 0x20 || c == '\x7f';
}
/// text with every control character written as \xNN ("\x1b", "\x7f"); with every_non_ascii,
/// every byte >= 0x80 too (text that is not valid UTF-8 cannot be shown as characters).
[[nodiscard]] std::string escaped(std::string_view text, bool every_non_ascii = false);

/// text, or its first limit bytes (whole UTF-8 characters) and its length when it is longer, with
/// its control characters escaped().
[[nodiscard]] std::string shown(std::string_view text, std::size_t limit = kMaxShownBytes);

}  // namespace quadfault::core
