#pragma once
// One run at a time per output folder (issue 11): a run or merge holds an exclusive lock on
// OUT/.quadfault.lock (an empty file; fcntl record lock, released by the kernel when the process
// ends, even by SIGKILL) from before it cleans or writes anything until it exits.
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace quadfault::matrix {

/// The lock file's name in an output folder.
inline constexpr std::string_view kOutputLockName = ".quadfault.lock";

/// Another process holds the folder: the message names the folder and the holder's pid.
class OutputBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The output folder, or a folder the run writes into, cannot be created (a path through a file, no
/// permission, a read-only file system): the message names the folder and the system error. Bad
/// input, found before anything is written.
class OutputUnusable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputLock {
 public:
  /// Creates out_dir if needed and takes the lock without waiting; throws OutputBusy when another
  /// process holds it, OutputUnusable when the folder or the lock file cannot be created, and
  /// std::runtime_error when the lock itself fails.
  explicit OutputLock(const std::filesystem::path& out_dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace quadfault::matrix
