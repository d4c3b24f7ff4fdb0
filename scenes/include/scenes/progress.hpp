#pragma once
// A progress bar on stderr for anything that takes more than a couple of seconds. On a terminal it redraws
// one line; otherwise it prints a line at every 10 %. Silent when quiet or before `delay_s` has passed.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace scenes {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool quiet, double delay_s = 2.0);
  ~Progress();
  // Reports `done` of `total` units finished (thread-safe).
  void update(std::size_t done);
  // Ends the line (if one was drawn).
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  bool quiet_;
  bool tty_;
  double delay_s_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int last_decile_ = -1;
  bool drawn_ = false;
  bool finished_ = false;
  std::mutex mutex_;
};

}  // namespace scenes
