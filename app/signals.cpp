#include "signals.hpp"

#include <unistd.h>
#include <csignal>

namespace df::app {

namespace {

// The one piece of process-wide state: what a signal handler may touch.
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

void on_signal(int sig) {
  if (g_stop.load()) _exit(128 + sig);  // the second signal: now
  g_signal = sig;
  g_stop.store(true);
  const char msg[] = "\nstopping after this step (again to quit at once)\n";
  [[maybe_unused]] const ssize_t w = write(STDERR_FILENO, msg, sizeof msg - 1);
}

}  // namespace

const std::atomic<bool>& install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  return g_stop;
}

int stop_signal() { return g_signal; }

}  // namespace df::app
