#include "output_paths.hpp"

#include <fmt/format.h>

#include <system_error>

#include "exit_codes.hpp"

namespace quadfault::cli {

namespace fs = std::filesystem;

namespace {

void require_not_an_input(const std::string& option, const fs::path& out, const std::vector<fs::path>& inputs) {
  for (const fs::path& input : inputs) {
    std::error_code ec;
    if (!input.empty() && fs::equivalent(out, input, ec))
      throw UsageError(fmt::format("{} '{}': is the input {}; refusing to overwrite an input", option, out.string(),
                                   input.string()));
  }
}

}  // namespace

void check_output_file(const std::string& option, const std::string& path, const std::vector<fs::path>& inputs) {
  if (path.empty()) throw UsageError(option + ": empty path");
  const fs::path out(path);
  if (!out.has_filename() || out.filename() == "." || out.filename() == "..")
    throw UsageError(fmt::format("{} '{}': names a directory, expected a file path", option, path));
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(out, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UsageError(fmt::format("{} '{}': {}", option, path, ec.message()));
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw UsageError(fmt::format("{} '{}': exists and is not a regular file (a directory, device, FIFO or "
                                 "symlink); refusing to replace it",
                                 option, path));
  require_not_an_input(option, out, inputs);
}

void check_output_dir(const std::string& option, const std::string& path, const std::vector<fs::path>& inputs) {
  if (path.empty()) throw UsageError(option + ": empty path");
  const fs::path out(path);
  std::error_code ec;
  const fs::file_status status = fs::status(out, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UsageError(fmt::format("{} '{}': {}", option, path, ec.message()));
  if (fs::exists(status) && !fs::is_directory(status))
    throw UsageError(fmt::format("{} '{}': exists and is not a directory", option, path));
  require_not_an_input(option, out, inputs);
}

}  // namespace quadfault::cli
