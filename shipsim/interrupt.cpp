#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>

#include "command.hpp"

namespace shipsim {

namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

extern "C" void on_signal(int signal_number) {
  if (g_interrupted.exchange(true)) _exit(kExitSignalBase + signal_number);  // the second signal
  g_signal.store(signal_number);
}

}  // namespace

InterruptHandler::InterruptHandler() {
  g_interrupted.store(false);
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // file writes in progress are not cut short
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptHandler::~InterruptHandler() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

const std::atomic<bool>* InterruptHandler::flag() const { return &g_interrupted; }
int InterruptHandler::signal_number() const { return g_signal.load(); }
int InterruptHandler::exit_code() const {
  const int number = g_signal.load();
  return kExitSignalBase + (number != 0 ? number : SIGINT);
}

}  // namespace shipsim
