#pragma once
// The exit codes of every quadfault command, and the error type of a bad command line.
#include <stdexcept>

namespace quadfault::cli {

/// A bad command-line value (gain override, shard list): exit code 2. Scenario and matrix files
/// raise faults::ScenarioError, shard sets matrix::MergeError, a corrupt file under OUT/cells
/// matrix::CorruptCellFile; every other exception is internal (3).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most worker threads -j accepts (a negative or absurd count is a bad command line).
inline constexpr int kMaxThreads = 1024;

inline constexpr int kExitOk = 0;             ///< done; every gate held
inline constexpr int kExitGateFailed = 1;     ///< done, but a gate of the matrix failed
inline constexpr int kExitBadInput = 2;       ///< bad command line, scenario or matrix file; nothing written
inline constexpr int kExitInternalError = 3;  ///< an unexpected error inside quadfault

}  // namespace quadfault::cli
