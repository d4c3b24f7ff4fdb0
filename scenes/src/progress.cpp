#include "scenes/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace scenes {

Progress::Progress(std::string label, std::size_t total, bool quiet, double delay_s)
    : label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      delay_s_(delay_s),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done) {
  if (quiet_ || total_ == 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (elapsed_s < delay_s_ && done < total_) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0;
  const double eta_s = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_draw_).count() < 0.1 && done < total_) return;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar += std::string(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %5.1f%%  %.1f/s  ETA %.0f s   ", label_.c_str(), bar.c_str(),
                 done, total_, 100 * fraction, rate, eta_s);
    drawn_ = true;
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %zu/%zu (%.0f%%), %.1f/s, ETA %.0f s\n", label_.c_str(), done, total_,
                 100 * fraction, rate, eta_s);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (drawn_) std::fprintf(stderr, "\n");
}

}  // namespace scenes
