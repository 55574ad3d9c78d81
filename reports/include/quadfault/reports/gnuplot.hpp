#pragma once
// Runs gnuplot as an external program (Debian package gnuplot-nox; terminals svg and pngcairo).
#include <filesystem>
#include <optional>
#include <string>

namespace quadfault::reports {

/// Why `executable` cannot draw our plots, or nullopt when it can: runs
/// `executable -e "set terminal pngcairo; set terminal svg"` and reports a missing program, a
/// failed start or a non-zero exit (e.g. a gnuplot built without cairo).
[[nodiscard]] std::optional<std::string> gnuplot_unavailable_reason(const std::string& executable);

/// Runs `executable script_name` with `directory` as the working directory (so scripts name their
/// files relative to it), stdout discarded. Returns nullopt on exit status 0, otherwise a message
/// with the status and the start of gnuplot's stderr. Never throws for a failing gnuplot.
[[nodiscard]] std::optional<std::string> run_gnuplot(const std::string& executable, const std::filesystem::path& directory,
                                                     const std::string& script_name);

}  // namespace quadfault::reports
