// Where the CLI finds the scenario catalog and the paper matrix: beside an installed binary
// (P/bin/quadfault reads P/share/quadfault/..., so an installed tree can be moved), else in the
// source tree it was built from.
#include <filesystem>
#include <string>
#include <system_error>

#include "commands.hpp"

namespace quadfault::cli {

namespace {

std::string installed_or_source(const char* data_relative, const char* source_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path() / QUADFAULT_DATA_DIR_FROM_BIN / data_relative;
    if (fs::exists(installed, ec)) return installed.lexically_normal().string();
  }
  return source_path;
}

}  // namespace

const char* default_catalog_dir() noexcept {
  static const std::string dir = installed_or_source("faults/catalog", QUADFAULT_CATALOG_DIR);
  return dir.c_str();
}

const char* paper_matrix_file() noexcept {
  static const std::string file = installed_or_source("reports/matrices/paper.yaml", QUADFAULT_PAPER_MATRIX);
  return file.c_str();
}

}  // namespace quadfault::cli
