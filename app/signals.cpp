#include "signals.hpp"

#include <time.h>
#include <unistd.h>
#include <csignal>

namespace df::app {

namespace {

// The one piece of process-wide state: what a signal handler may touch.
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
std::atomic<double> g_first{0};  // monotonic seconds of the first signal
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<double>::is_always_lock_free,
              "a signal handler may touch only lock-free atomics");

// A second signal within this time of the first is the same request delivered twice:
// coreutils' timeout, for one, sends its signal to the process and then to its process
// group, and a scheduler or wrapper script may do the same. Quitting at once on it would
// lose the checkpoint the first signal asked for.
constexpr double duplicate_window = 1.0;

double monotonic_seconds() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void on_signal(int sig) {
  const double now = monotonic_seconds();
  if (g_stop.load()) {
    if (now - g_first.load() < duplicate_window) return;  // the same request again
    _exit(128 + sig);                                     // a second request: now
  }
  g_first.store(now);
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
