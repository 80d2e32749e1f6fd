#include "progress_bar.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace floquet::cli {

ProgressBar::ProgressBar(std::string what, std::string unit, double quiet_seconds,
                         bool terminal_only)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      quiet_seconds_(quiet_seconds),
      terminal_(isatty(STDERR_FILENO) != 0),
      terminal_only_(terminal_only) {}

ProgressBar::~ProgressBar() {
  if (drawn_ && terminal_) std::fputc('\n', stderr);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (elapsed < quiet_seconds_ || total == 0 || (terminal_only_ && !terminal_)) return;
  const double rate = static_cast<double>(done) / elapsed;
  const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
  const int decile = static_cast<int>(10 * done / total);
  if (!terminal_ && decile == last_decile_) return;
  last_decile_ = decile;
  std::fprintf(stderr, "%s%s: %zu/%zu %s (%.0f %%), %.0f %s/s, ETA %.0f s%s", terminal_ ? "\r" : "",
               what_.c_str(), done, total, unit_.c_str(),
               100.0 * static_cast<double>(done) / static_cast<double>(total), rate, unit_.c_str(),
               std::ceil(eta), terminal_ ? "\033[K" : "\n");
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace floquet::cli
