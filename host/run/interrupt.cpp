#include "host/run/interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace gbdvib {
namespace {
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_exit_at_once = 0;

template <std::size_t N>
void say(const char (&text)[N]) {
  const ssize_t n = ::write(2, text, N - 1);  // async-signal-safe; nothing to do if it fails
  (void)n;
}

extern "C" void on_signal(int sig) {
  if (g_exit_at_once) {
    if (sig == SIGINT)
      say("\ngbdvib: interrupted by SIGINT while setting up the run (mesh, grains, model): nothing was written\n");
    else
      say("\ngbdvib: interrupted by SIGTERM while setting up the run (mesh, grains, model): nothing was written\n");
    ::_exit(128 + sig);
  }
  g_signal = sig;
}

void install() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking write returns, the loop sees the flag soon
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
}  // namespace

void install_interrupt_handlers() {
  g_exit_at_once = 0;
  g_signal = 0;
  install();
}

void record_interrupts() {
  g_exit_at_once = 0;
  install();
}

void exit_on_interrupt() {
  g_exit_at_once = 1;
  install();
}

int interrupt_signal() { return g_signal; }

}  // namespace gbdvib
