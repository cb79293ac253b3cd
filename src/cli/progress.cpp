#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace ecosim {

Progress::Progress(std::string what, int total, bool enabled)
    : what_(std::move(what)),
      total_(total),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(int done) {
  if (!enabled_ || total_ <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  const int decile = done * 10 / total_;
  if (tty_ ? (now - last_draw_ < std::chrono::milliseconds(200) && done < total_)
           : decile == last_decile_) {
    return;
  }
  last_draw_ = now;
  last_decile_ = decile;
  const double secs = std::chrono::duration<double>(now - start_).count();
  const double rate = secs > 0 ? done / secs : 0.0;
  const int left = rate > 0 ? static_cast<int>((total_ - done) / rate + 0.5) : 0;
  std::fprintf(stderr, "%s%s: %d/%d (%.0f %%), %.1f/s, %d:%02d:%02d left%s", tty_ ? "\r" : "",
               what_.c_str(), done, total_, 100.0 * done / total_, rate, left / 3600,
               left / 60 % 60, left % 60, tty_ ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace ecosim
