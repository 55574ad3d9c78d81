#include "quadfault/matrix/progress.hpp"

#include <unistd.h>

#include <string>

namespace quadfault::matrix {

Progress::Progress(std::size_t total, bool terminal, std::FILE* stream, std::chrono::seconds line_period)
    : total_(total), terminal_(terminal), stream_(stream), line_period_(line_period),
      start_(std::chrono::steady_clock::now()), last_line_(start_) {}

bool Progress::stderr_is_terminal() noexcept { return ::isatty(STDERR_FILENO) == 1; }

void Progress::cell_done() {
  const std::lock_guard lock(mutex_);
  ++done_;
  const auto now = std::chrono::steady_clock::now();
  if (terminal_ || now - last_line_ >= line_period_) {
    last_line_ = now;
    draw(false);
  }
}

void Progress::finish() {
  const std::lock_guard lock(mutex_);
  draw(true);
}

void Progress::draw(bool final_line) {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done_) / elapsed_s : 0.0;
  const double eta_s = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::fprintf(stream_, "\r[%s%s] %zu/%zu cells  %.1f cells/s  ETA %.0f s", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done_, total_, rate, eta_s);
    if (final_line) std::fputc('\n', stream_);
  } else {
    std::fprintf(stream_, "matrix: %zu/%zu cells, %.1f cells/s, ETA %.0f s\n", done_, total_, rate, eta_s);
  }
  std::fflush(stream_);
}

}  // namespace quadfault::matrix
