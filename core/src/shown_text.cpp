#include "quadfault/core/detail/shown_text.hpp"

namespace quadfault::core {

std::string escaped(std::string_view text, bool every_non_ascii) {
  std::string out;
  out.reserve(text.size());
  constexpr char kHex[] = "0123456789abcdef";
  for (char c : text) {
    if (!is_control_character(c) && !(every_non_ascii && static_cast<unsigned char>(c) >= 0x80)) {
      out += c;
      continue;
    }
    const auto u = static_cast<unsigned char>(c);
    out += {'\\', 'x', kHex[u >> 4], kHex[u & 0xFu]};
  }
  return out;
}

std::string shown(std::string_view text, std::size_t limit) {
  if (text.size() <= limit) return escaped(text);
  std::size_t cut = limit;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u) --cut;  // whole UTF-8 characters
  return escaped(text.substr(0, cut)) + "... (" + std::to_string(text.size()) + " bytes in all)";
}

}  // namespace quadfault::core
