// SIGINT and SIGTERM: the first asks the run to stop after the current step (it then
// writes a checkpoint and the outputs due); a second one a second or more later exits at
// once (one sooner is the first delivered twice, as timeout(1) does, and is ignored).
#pragma once

#include <atomic>

namespace df::app {

// Installs the handlers; the flag becomes true at the first signal.
const std::atomic<bool>& install_stop_handlers();

// The signal that raised the flag (0 if none).
int stop_signal();

}  // namespace df::app
