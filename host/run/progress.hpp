// The progress bar of a run on stderr: phase, strain, axial stress, cells broken, steps/s and
// an estimate of the time left to the end criterion it names; redrawn in place on a terminal
// (the rest of the line cleared: the criterion's name changes its length), a line every 5 s
// otherwise.
#pragma once
#include <string>

#include "host/case/case_spec.hpp"
#include "host/run/run.hpp"

namespace gbdvib {

class Progress {
 public:
  // The run's progress towards an end criterion (0 … 1) and what that criterion is ("stop.strain").
  struct Fraction {
    double value;
    const char* to;
  };
  Progress(const CaseSpec& cs, bool quiet);
  // frac: the progress the ETA is computed from, named in the line ("ETA <= 40 s to stop.strain");
  // steps_done since the loop started in this process (a restart counts from the restart).
  void update(Phase phase, long long step, double t, double strain, double stress, long long cells_broken,
              Fraction frac, long long steps_done, double wall, bool force);
  void done();

 private:
  const CaseSpec& cs_;
  bool on_, tty_;
  double last_ = -1e9;
};

}  // namespace gbdvib
