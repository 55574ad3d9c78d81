#pragma once
// Reading an input file (scenario, matrix) for the strict readers: bounded in size, so that
// `fly /dev/zero` or a huge file is a clear bad-input error (ScenarioError), not an exhausted memory.
// Internal (detail/): the scenario and matrix readers.
#include <cstddef>
#include <filesystem>
#include <string>

#include "quadfault/faults/scenario_error.hpp"

namespace quadfault::faults {

/// The largest input file read, in bytes (the largest catalog file is under 4 KiB).
inline constexpr std::size_t kMaxInputBytes = 1u << 20;

/// The whole file; throws ScenarioError naming the file when it cannot be opened or read (a
/// directory, a symlink loop) or holds more than kMaxInputBytes.
[[nodiscard]] std::string read_input_file(const std::filesystem::path& file);

}  // namespace quadfault::faults
