#include "quadfault/faults/detail/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace quadfault::faults {

std::string read_input_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec) throw ScenarioError(file.string(), std::nullopt, "", "", fmt::format("cannot read the file: {}", ec.message()));
  if (std::filesystem::is_directory(status))
    throw ScenarioError(file.string(), std::nullopt, "", "", "cannot read the file: it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string(), std::nullopt, "", "", fmt::format("cannot open the file: {}", std::strerror(errno)));
  std::string text;
  char buffer[65536];
  // Reads at most one byte past the limit, so a device that never ends (/dev/zero) stops here too.
  while (text.size() <= kMaxInputBytes && in.read(buffer, sizeof buffer).gcount() > 0)
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxInputBytes)
    throw ScenarioError(file.string(), std::nullopt, "", "",
                        fmt::format("the file is larger than the limit of {} bytes", kMaxInputBytes));
  if (in.bad()) throw ScenarioError(file.string(), std::nullopt, "", "", "cannot read the file");
  return text;
}

}  // namespace quadfault::faults
