#pragma once
// Whether a file is a shared library this process can map (the plugin loader asks before dlopen).
// Internal (detail/): plugin_loader.cpp uses it; tests/matrix/elf_check_test.cpp checks it.
#include <filesystem>
#include <string>

namespace quadfault::matrix::detail {

/// What makes the file no shared library of this build's class and byte order that dlopen can map
/// without reading past its end, in words for an error message; empty if nothing.
[[nodiscard]] std::string elf_problem(const std::filesystem::path& file);

}  // namespace quadfault::matrix::detail
