#pragma once
// SIGINT and SIGTERM for the long-running commands (run, check, sweep): the first signal sets an atomic flag
// (async-signal-safe) that the run loop polls after every step (scenes::RunOptions::cancel,
// scenes::SweepOptions::cancel), so the step in progress finishes and the outputs are written whole with
// status "interrupted"; the command then exits with kExitSignalBase + the signal's number (130 for SIGINT,
// 143 for SIGTERM). A second signal exits at once with that code, writing nothing more.

#include <atomic>

namespace shipsim {

// Installs the handlers for its lifetime and restores the previous ones when destroyed. One at a time.
class InterruptHandler {
 public:
  InterruptHandler();
  ~InterruptHandler();
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

  // Becomes true at the first SIGINT or SIGTERM.
  const std::atomic<bool>* flag() const;
  bool interrupted() const { return flag()->load(); }
  // The first signal's number (0 before any) and the exit code it calls for (128 + its number).
  int signal_number() const;
  int exit_code() const;
};

}  // namespace shipsim
