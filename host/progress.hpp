// The progress bar of a run on stderr: phase, strain, axial stress, cells broken, steps/s and
// an estimate of the time left; redrawn in place on a terminal, a line every 5 s otherwise.
#pragma once
#include <string>

#include "case_spec.hpp"
#include "run.hpp"

namespace gbdvib {

class Progress {
 public:
  Progress(const CaseSpec& cs, bool quiet);
  // frac: the run's progress towards its first end criterion (0 … 1); steps_done since the
  // loop started in this process (a restart counts from the restart).
  void update(Phase phase, long long step, double t, double strain, double stress, long long cells_broken,
              double frac, long long steps_done, double wall, bool force);
  void done();

 private:
  const CaseSpec& cs_;
  bool on_, tty_;
  double last_ = -1e9;
};

}  // namespace gbdvib
