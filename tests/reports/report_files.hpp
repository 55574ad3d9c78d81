#pragma once
// Reading what a report wrote, in the reports tests.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace quadfault::reports::testing {

/// The file's bytes ("" when it cannot be read).
inline std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace quadfault::reports::testing
