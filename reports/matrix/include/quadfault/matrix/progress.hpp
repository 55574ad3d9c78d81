#pragma once
// Progress of a matrix run on stderr: a bar on a terminal (done/total, rate, ETA), plain periodic
// lines otherwise (CI logs). Thread-safe; never part of the output files.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>

namespace quadfault::matrix {

class Progress {
 public:
  /// total: cells to fly; terminal: draw a bar (else a line every `line_period`).
  Progress(std::size_t total, bool terminal, std::FILE* stream = stderr,
           std::chrono::seconds line_period = std::chrono::seconds(10));
  /// Whether stderr is a terminal.
  [[nodiscard]] static bool stderr_is_terminal() noexcept;
  void cell_done();
  void finish();

 private:
  void draw(bool final_line);
  std::size_t total_, done_ = 0;
  bool terminal_;
  std::FILE* stream_;
  std::chrono::seconds line_period_;
  std::chrono::steady_clock::time_point start_, last_line_;
  std::mutex mutex_;
};

}  // namespace quadfault::matrix
