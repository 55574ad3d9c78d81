#pragma once
// The exit codes of every quadfault command.
namespace quadfault::cli {

inline constexpr int kExitOk = 0;             ///< done; every gate held
inline constexpr int kExitGateFailed = 1;     ///< done, but a gate of the matrix failed
inline constexpr int kExitBadInput = 2;       ///< bad command line, scenario or matrix file; nothing written
inline constexpr int kExitInternalError = 3;  ///< an unexpected error inside quadfault

}  // namespace quadfault::cli
