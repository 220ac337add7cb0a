// When a run ends, and how near it is. stop.steps and stop.time_s end it before the step that
// would pass them; stop.strain, the specimen's failure (the stress below stop.post_peak_fraction
// of the peak) and the end of the SFUT's flight are seen in a sample of step n (the engine
// already at n + 1) and end it at n + 1: the criterion is pending, the next iteration is the
// last. Either way the last iteration samples the final step without keeping its advance (the
// engine is put back), so that the last row, summary.json and final_state.h5 describe the same
// step.
#pragma once
#include <string>

#include "host/case/case_spec.hpp"
#include "host/run/loop_state.hpp"
#include "host/run/progress.hpp"

namespace gbdvib {

// The stop reason of a run that ended past its peak, the stress fallen below
// stop.post_peak_fraction of it: a study's own UCS run must end so (its peak is then the UCS).
inline constexpr const char* kPostPeakStop = "stress fell below stop.post_peak_fraction of the peak";

class EndCriteria {
 public:
  explicit EndCriteria(const CaseSpec& cs) : cs_(cs) {}

  // Before a step: whether this iteration is the last (a criterion pending, or the step or the
  // time limit reached).
  bool last_step(const LoopState& ls);
  // What a sample decided of the specimen's failure: nothing; failure, which ends the run; or
  // failure of an SFUT after its release with sfut.after_failure_time_s, whose fragments fly on
  // (the flight phase).
  enum class Failure { none, ends, flight };
  // After the sample of a step that is not the last: the strain limit, the failure (ls.failed,
  // its time, the flight phase), the end of the flight.
  Failure after_sample(LoopState& ls, const SeriesRow& row, bool past_peak);
  bool decided() const { return !pending_.empty(); }
  const std::string& reason() const { return pending_; }

  // The run's progress towards the end criterion nearest by this measure, and its name: the
  // ETA says what it is the time to. The post-peak stop, which most runs end at, cannot be
  // foreseen before the peak, so the ETA before it is an upper bound (to stop.strain, usually).
  Progress::Fraction progress(const LoopState& ls, const SeriesRow& now, double release_target) const;

 private:
  const CaseSpec& cs_;
  std::string pending_;  // the criterion met, "" while none is
};

}  // namespace gbdvib
