#pragma once
// What bench_table, bench_compare and controller_latency share: their command line's exit codes, the
// checked reading of Google Benchmark's JSON (an error names the file, the entry and the field), and
// their output files, checked and written as the quadfault CLI's (reports/cli/output_paths.hpp,
// reports::write_file_atomically). Bad input is exit 2 (BadInput), anything else an internal error,
// exit 3.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace quadfault::bench {

inline constexpr int kExitBadInput = 2;       ///< a bad argument or input file; nothing written
inline constexpr int kExitInternalError = 3;  ///< an unexpected error inside the tool

/// Bad input (a file, entry, field or argument, named in the message): exit 2.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses the command line: nullopt to go on, else the exit code (0 after --help, 2 for a bad
/// argument; CLI11's own codes, 105 and up, are not the project's).
[[nodiscard]] inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  return std::nullopt;
}

/// Nanoseconds per unit of Google Benchmark's "time_unit" (ns, us, ms, s); else an error naming it.
[[nodiscard]] double unit_ns(const std::string& unit);

/// b[key], which must be there and be of the JSON type `is` tests; else an error naming the field
/// and its value.
const nlohmann::json& field(const nlohmann::json& b, const char* key, bool (nlohmann::json::*is)() const noexcept,
                            const char* type);

/// b[key] as T when it is there (checked as field() does), else `absent`.
template <class T>
[[nodiscard]] T field_or(const nlohmann::json& b, const char* key, bool (nlohmann::json::*is)() const noexcept,
                         const char* type, T absent) {
  return b.contains(key) ? field(b, key, is, type).get<T>() : absent;
}

/// b[key] as a time in ns (scaled by b's "time_unit"): a finite number above 0, else an error naming
/// the field and its value (a zero time would make a ratio of inf).
[[nodiscard]] double positive_time_ns(const nlohmann::json& b, const char* key);

/// The JSON document in `file`: BadInput naming the file when it is not a regular file (a FIFO would
/// block the read) or not JSON (nlohmann's message gives the line and column).
[[nodiscard]] nlohmann::json read_json_file(const std::filesystem::path& file);

/// The document's "benchmarks" array; BadInput naming the file when there is none.
const nlohmann::json& benchmarks_of(const nlohmann::json& doc, const std::filesystem::path& file);

/// BadInput unless the output file `path` (given by `option`) passes the quadfault CLI's rules
/// (cli::check_output_file: a name, not a folder, device, FIFO or symlink, none of the inputs, and
/// creatable): checked before any work, so that bad input writes nothing.
void check_out_path(const std::string& option, const std::string& path, const std::vector<std::filesystem::path>& inputs);

/// Writes text to path atomically (reports::write_file_atomically: whole or not there); a failure
/// now, after check_out_path passed (a full disk), is an internal error naming the path.
void write_out(const std::string& path, std::string_view text);

/// A table cell of Markdown: '|' escaped, so that a benchmark name holding one does not split its row.
[[nodiscard]] std::string markdown_cell(std::string_view text);

}  // namespace quadfault::bench
