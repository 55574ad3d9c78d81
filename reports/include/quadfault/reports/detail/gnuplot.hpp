#pragma once
// Runs gnuplot as an external program (Debian package gnuplot-nox; terminals svg and pngcairo).
// Internal (detail/): write_report and the matrix's plots.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace quadfault::reports {

/// Why `executable` cannot draw our plots, or nullopt when it can: runs
/// `executable -e "set terminal pngcairo; set terminal svg"` and reports a missing program, a
/// failed start or a non-zero exit (e.g. a gnuplot built without cairo). It runs in `directory`, an
/// existing folder the caller writes into (its stderr goes to a temporary file there, removed), so
/// that no other folder (TMPDIR) must be usable.
[[nodiscard]] std::optional<std::string> gnuplot_unavailable_reason(const std::string& executable,
                                                                    const std::filesystem::path& directory);

/// Runs `executable script_name` with `directory` as the working directory (so scripts name their
/// files relative to it), stdout discarded. Returns nullopt on exit status 0, otherwise a message
/// with the status and the start of gnuplot's stderr. Never throws for a failing gnuplot.
[[nodiscard]] std::optional<std::string> run_gnuplot(const std::string& executable, const std::filesystem::path& directory,
                                                     const std::string& script_name);

/// A gnuplot single-quoted string ('' stands for '; a control character becomes a space: a newline
/// would end the string and run the rest of the text as gnuplot commands, system() among them).
[[nodiscard]] std::string gnuplot_string(std::string_view text);

/// Runs one plot `body` (gnuplot commands, data files relative to dir) to <stem>.svg and <stem>.png
/// in dir, through temporary outputs renamed into place, and keeps the script as <stem>.gp. Appends
/// the two image names to `images`; returns the note on failure (nothing renamed into place).
[[nodiscard]] std::optional<std::string> draw_svg_png(const std::filesystem::path& dir, const std::string& stem,
                                                      const std::string& body, const std::string& gnuplot,
                                                      std::vector<std::string>& images);

}  // namespace quadfault::reports
