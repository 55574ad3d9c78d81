#include "quadfault/core/names.hpp"

#include <algorithm>

namespace quadfault::core {

std::optional<std::string> name_problem(std::string_view name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
  if (!ok) return "must be non-empty, of a-z, 0-9, '-' and '_' (it names output files)";
  if (name.size() > kMaxNameBytes)
    return "longer than " + std::to_string(kMaxNameBytes) + " characters (it is part of file names)";
  return std::nullopt;
}

std::optional<std::string> gain_name_problem(std::string_view name) {
  const bool printable =
      !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return c > ' ' && c < '\x7f' && c != '='; });
  if (!printable) return "a gain's name is non-empty printable ASCII without spaces or '=' (-g NAME=VALUE sets it)";
  return std::nullopt;
}

}  // namespace quadfault::core
