#include "output_paths.hpp"

#include <fmt/format.h>

#include <system_error>

#include "exit_codes.hpp"
#include "quadfault/matrix/plugin_loader.hpp"
#include "quadfault/reports/atomic_file.hpp"

namespace quadfault::cli {

namespace fs = std::filesystem;

namespace {

void require_not_an_input(const std::string& option, const fs::path& out, std::vector<fs::path> inputs) {
  // The plugin libraries this process loaded (--plugin, a matrix's `plugins:`) are inputs too.
  for (const matrix::LoadedPlugin& plugin : matrix::loaded_plugins()) inputs.push_back(plugin.file);
  for (const fs::path& input : inputs) {
    std::error_code ec;
    if (!input.empty() && fs::equivalent(out, input, ec))
      throw UsageError(fmt::format("{} '{}': is the input {}; refusing to overwrite an input", option, out.string(),
                                   input.string()));
  }
}

/// An empty path, or "-", which many tools read as standard output: these outputs are written
/// atomically, under a temporary name beside them, so they are always named files or folders.
void require_a_name(const std::string& option, const std::string& path) {
  if (path.empty()) throw UsageError(option + ": empty path");
  if (path == "-")
    throw UsageError(fmt::format("{} '-': standard output is not an output here (it is written under a temporary name "
                                 "first, then renamed); name a path, ./- for a file called '-'",
                                 option));
}

}  // namespace

void check_output_file(const std::string& option, const std::string& path, const std::vector<fs::path>& inputs) {
  require_a_name(option, path);
  const fs::path out(path);
  if (!out.has_filename() || out.filename() == "." || out.filename() == "..")
    throw UsageError(fmt::format("{} '{}': names a directory, expected a file path", option, path));
  // The file is written beside itself first (reports::write_file_atomically): that name must fit too.
  const std::size_t name_bytes = out.filename().native().size();
  if (name_bytes + reports::kLongestTemporarySuffix.size() > reports::kMaxFileNameBytes)
    throw UsageError(fmt::format("{} '{}': the file name is {} bytes; with the temporary suffix of up to {} bytes it "
                                 "is written under first, it must be at most {} bytes (the file-system limit is {})",
                                 option, path, name_bytes, reports::kLongestTemporarySuffix.size(),
                                 reports::kMaxFileNameBytes - reports::kLongestTemporarySuffix.size(),
                                 reports::kMaxFileNameBytes));
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(out, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UsageError(fmt::format("{} '{}': {}", option, path, ec.message()));
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw UsageError(fmt::format("{} '{}': exists and is not a regular file (a directory, device, FIFO or "
                                 "symlink); refusing to replace it",
                                 option, path));
  require_not_an_input(option, out, inputs);
  if (const auto reason = reports::why_unwritable(out)) throw UsageError(fmt::format("{} '{}': {}", option, path, *reason));
}

void check_output_dir(const std::string& option, const std::string& path, const std::vector<fs::path>& inputs) {
  require_a_name(option, path);
  const fs::path out(path);
  std::error_code ec;
  const fs::file_status status = fs::status(out, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UsageError(fmt::format("{} '{}': {}", option, path, ec.message()));
  if (fs::exists(status) && !fs::is_directory(status))
    throw UsageError(fmt::format("{} '{}': exists and is not a directory", option, path));
  // A symlink to a folder is followed; one to nothing would stand where the folder is to be made.
  if (!fs::exists(status) && fs::is_symlink(fs::symlink_status(out, ec)))
    throw UsageError(fmt::format("{} '{}': is a symlink to '{}', which does not exist", option, path,
                                 fs::read_symlink(out, ec).string()));
  require_not_an_input(option, out, inputs);
}

}  // namespace quadfault::cli
