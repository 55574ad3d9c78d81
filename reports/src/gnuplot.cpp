#include "quadfault/reports/detail/gnuplot.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/reports/atomic_file.hpp"

extern char** environ;

namespace quadfault::reports {
namespace {

/// Runs argv in `directory`, stderr into `stderr_path`; returns nullopt on exit 0, else the reason.
std::optional<std::string> run_process(std::vector<std::string> argv, const std::filesystem::path& directory,
                                       const std::filesystem::path& stderr_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, directory.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) return fmt::format("cannot start '{}': {}", argv[0], std::strerror(spawn_error));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return fmt::format("cannot wait for '{}': {}", argv[0], std::strerror(errno));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return std::nullopt;
  // posix_spawnp reports a missing program as exit status 127 of the child on glibc.
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return fmt::format("'{}' was not found", argv[0]);
  std::ifstream err(stderr_path);
  std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  if (text.size() > 400) text.resize(400);
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  const std::string how = WIFEXITED(status) ? fmt::format("exited with status {}", WEXITSTATUS(status))
                                            : fmt::format("was killed by signal {}", WTERMSIG(status));
  return fmt::format("'{}' {}: {}", argv[0], how, text);
}

/// run_process with the stderr file beside the scripts, removed afterwards. The path is absolute
/// because the child opens it after changing into `directory`.
std::optional<std::string> run_and_clean(std::vector<std::string> argv, const std::filesystem::path& directory) {
  const std::filesystem::path stderr_path = temporary_path_for(std::filesystem::absolute(directory) / "gnuplot.stderr");
  std::optional<std::string> result = run_process(std::move(argv), directory, stderr_path);
  std::error_code ignored;
  std::filesystem::remove(stderr_path, ignored);
  return result;
}

}  // namespace

std::optional<std::string> gnuplot_unavailable_reason(const std::string& executable, const std::filesystem::path& directory) {
  std::optional<std::string> reason = run_and_clean({executable, "-e", "set terminal pngcairo; set terminal svg"}, directory);
  if (!reason) return std::nullopt;
  return fmt::format("{} (gnuplot with the svg and pngcairo terminals is needed; Debian: apt-get install gnuplot-nox)",
                     *reason);
}

std::optional<std::string> run_gnuplot(const std::string& executable, const std::filesystem::path& directory,
                                       const std::string& script_name) {
  return run_and_clean({executable, script_name}, directory);
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    // A newline would end the string and start a command of its own (system("...") runs a shell):
    // every control character becomes a space.
    out += core::is_control_character(c) ? ' ' : c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::optional<std::string> draw_svg_png(const std::filesystem::path& dir, const std::string& stem, const std::string& body,
                                const std::string& gnuplot, std::vector<std::string>& images) {
  const std::filesystem::path svg = dir / (stem + ".svg");
  const std::filesystem::path png = dir / (stem + ".png");
  const std::filesystem::path svg_tmp = temporary_path_for(svg);
  const std::filesystem::path png_tmp = temporary_path_for(png);
  const std::string script = fmt::format(
      "# quadfault plot script: gnuplot {stem}.gp (from this directory) writes {stem}.svg and {stem}.png\n"
      "set encoding utf8\n"
      "set terminal svg size 1000,750 noenhanced font 'Sans,12' background rgb 'white'\nset output {svg}\n{body}"
      "set terminal pngcairo size 1400,1050 noenhanced font 'Sans,13' background rgb 'white'\nset output {png}\n{body}"
      "unset output\n",
      fmt::arg("stem", stem), fmt::arg("svg", gnuplot_string(svg_tmp.filename().string())),
      fmt::arg("png", gnuplot_string(png_tmp.filename().string())), fmt::arg("body", body));
  // The script names the temporary outputs; the copy kept for readers names the final files.
  const std::string script_name = stem + ".gp";
  const std::string run_name = temporary_path_for(dir / script_name).filename().string();
  write_file_atomically(dir / run_name, script);
  std::optional<std::string> failure = run_gnuplot(gnuplot, dir, run_name);
  std::error_code ignored;
  std::filesystem::remove(dir / run_name, ignored);
  std::string kept = script;
  for (const auto& [tmp, final_name] : {std::pair{svg_tmp, svg}, std::pair{png_tmp, png}}) {
    const std::string from = gnuplot_string(tmp.filename().string());
    kept.replace(kept.find(from), from.size(), gnuplot_string(final_name.filename().string()));
  }
  write_file_atomically(dir / script_name, kept);
  if (failure || !std::filesystem::exists(svg_tmp) || !std::filesystem::exists(png_tmp)) {
    std::filesystem::remove(svg_tmp, ignored);
    std::filesystem::remove(png_tmp, ignored);
    return fmt::format("{}: {}", script_name, failure.value_or("gnuplot wrote no output"));
  }
  commit_file(svg_tmp, svg);
  commit_file(png_tmp, png);
  images.push_back(svg.filename().string());
  images.push_back(png.filename().string());
  return std::nullopt;
}

}  // namespace quadfault::reports
