// Progress of long work on stderr: silent for the first second, then a line rewritten in place
// on a terminal (points done, rate, ETA), or a plain line about every 10 % when stderr is a file
// or a pipe. The library reports progress through callbacks; this turns them into text.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace floquet::cli {

class ProgressBar {
 public:
  // `what` names the work ("chart"), `unit` the items ("points"); nothing is shown before
  // `quiet_seconds`, and nothing at all when `terminal_only` and stderr is not a terminal.
  ProgressBar(std::string what, std::string unit, double quiet_seconds = 1.0,
              bool terminal_only = false);
  ~ProgressBar();  // ends the in-place line with a newline if one was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done, std::size_t total);

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_, unit_;
  Clock::time_point start_ = Clock::now();
  double quiet_seconds_ = 1.0;
  bool terminal_ = false, terminal_only_ = false, drawn_ = false;
  int last_decile_ = -1;
};

}  // namespace floquet::cli
