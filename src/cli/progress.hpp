#pragma once
// Progress of a long job on stderr: rewritten in place on a terminal, a line every tenth of the
// work otherwise (logs, CI).
#include <chrono>
#include <string>

namespace ecosim {

class Progress {
 public:
  Progress(std::string what, int total, bool enabled);
  void update(int done);  // `done` of `total` finished
  void finish();

 private:
  std::string what_;
  int total_;
  bool enabled_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace ecosim
