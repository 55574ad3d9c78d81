#pragma once
// Output paths are checked before anything is written (issue 11): nothing that is not a regular
// file is replaced, no output is one of the inputs (those given, and the plugin libraries loaded),
// and an empty or directory-shaped file path is refused; each failure is a UsageError (exit 2).
#include <filesystem>
#include <string>
#include <vector>

namespace quadfault::cli {

/// A file output (`fly -o`): non-empty, not "-" (standard output), not directory-shaped ("dir/", "."), not an existing
/// directory, device, FIFO or symlink, not the same file as any of inputs, and creatable
/// (reports::why_unwritable).
void check_output_file(const std::string& option, const std::string& path,
                       const std::vector<std::filesystem::path>& inputs);
/// A folder output (`--out`): non-empty, not "-", a directory when it exists, and not one of inputs.
void check_output_dir(const std::string& option, const std::string& path,
                      const std::vector<std::filesystem::path>& inputs);

}  // namespace quadfault::cli
