// Ctrl-C and SIGTERM. During a run the handler only records the signal; the time loop looks at
// it between steps and ends the run cleanly (a final checkpoint, the time series flushed). Before
// a run has written anything (meshing, grains, the model) there is nothing to save: the CLI
// makes a signal then end the process at once, with a message and the same exit code.
#pragma once

namespace gbdvib {

// Installs the recording handlers for SIGINT and SIGTERM and clears any recorded signal (a
// study or a calibration, when it starts).
void install_interrupt_handlers();
// Installs the recording handlers and keeps a signal already recorded (run_case, before it
// writes its first file: a signal during a study run's set-up is then seen by its time loop).
void record_interrupts();
// From now until record_interrupts (or install_interrupt_handlers): SIGINT or SIGTERM writes
// "gbdvib: interrupted by SIG… while setting up the run (…): nothing was written" to stderr and
// ends the process with 128 + the signal (130, 143), as an interrupted run does.
void exit_on_interrupt();
// The signal recorded since installation, or 0.
int interrupt_signal();

}  // namespace gbdvib
