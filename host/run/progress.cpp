#include "host/run/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace gbdvib {

Progress::Progress(const CaseSpec& cs, bool quiet) : cs_(cs), on_(cs.progress && !quiet), tty_(isatty(2)) {}

void Progress::update(Phase phase, long long step, double t, double strain, double stress, long long cells_broken,
                      Fraction fraction, long long steps_done, double wall, bool force) {
  if (!on_ || (!force && wall - last_ < (tty_ ? 0.5 : 5.0))) return;
  last_ = wall;
  const double frac = std::clamp(fraction.value, 0.0, 1.0);
  const double rate = wall > 0 ? steps_done / wall : 0.0;
  const double eta = frac > 0 ? wall * (1.0 - frac) / frac : 0.0;
  constexpr int kBar = 20;
  char bar[kBar + 1];
  const int filled = int(frac * kBar + 0.5);
  for (int i = 0; i < kBar; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kBar] = '\0';
  std::fprintf(stderr,
               "%s[%s] [%s] %3.0f %% %-9s step %lld  t %.4g ms  strain %.4f %%  stress %.2f MPa  "
               "cells broken %lld  %.3g steps/s  ETA <= %.0f s to %s%s",
               tty_ ? "\r" : "", cs_.name.c_str(), bar, 100 * frac, phase_name(phase), step, t * 1e3, strain * 100,
               stress * 1e-6, cells_broken, rate, eta, fraction.to, tty_ ? "\033[K" : "\n");
  std::fflush(stderr);
}

void Progress::done() {
  if (on_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace gbdvib
