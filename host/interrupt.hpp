// Ctrl-C and SIGTERM during a run: the handler only records the signal; the time loop looks at
// it between steps and ends the run cleanly (a final checkpoint, the time series flushed).
#pragma once

namespace gbdvib {

// Installs the handlers for SIGINT and SIGTERM (idempotent) and clears any recorded signal.
void install_interrupt_handlers();
// The signal received since installation, or 0.
int interrupt_signal();

}  // namespace gbdvib
