#include "host/run/end_criteria.hpp"

namespace gbdvib {

bool EndCriteria::last_step(const LoopState& ls) {
  if (pending_.empty() && (ls.t >= cs_.stop_time || ls.step >= cs_.stop_steps))
    pending_ = ls.t >= cs_.stop_time ? "time limit (stop.time_s)" : "step limit (stop.steps)";
  return !pending_.empty();
}

EndCriteria::Failure EndCriteria::after_sample(LoopState& ls, const SeriesRow& row, bool past_peak) {
  const bool sfut = cs_.test == TestKind::sfut;
  Failure failure = Failure::none;
  if (row.strain >= cs_.stop_strain) pending_ = "strain limit (stop.strain)";
  if (!ls.failed && past_peak && row.stress < cs_.stop_post_peak_fraction * ls.peak) {
    ls.failed = true;
    ls.failure_time = ls.t;
    if (!sfut || !ls.release.done || cs_.sfut.after_failure_time <= 0) {
      failure = Failure::ends;
      if (pending_.empty())
        pending_ = sfut && !ls.release.done
                       ? "the specimen failed before the release (stop.post_peak_fraction of the peak)"
                       : kPostPeakStop;
    } else {
      failure = Failure::flight;
      ls.phase = Phase::flight;
    }
  }
  if (pending_.empty() && ls.phase == Phase::flight && ls.t >= ls.failure_time + cs_.sfut.after_failure_time)
    pending_ = "failure, then sfut.after_failure_time of flight";
  return failure;
}

Progress::Fraction EndCriteria::progress(const LoopState& ls, const SeriesRow& now, double release_target) const {
  Progress::Fraction f{now.strain / cs_.stop_strain, "stop.strain"};
  const auto take = [&](double x, const char* to) {
    if (x > f.value) f = {x, to};
  };
  take(ls.t / cs_.stop_time, "stop.time_s");
  take(double(ls.step) / cs_.stop_steps, "stop.steps");
  if (cs_.test == TestKind::sfut && !ls.release.done && release_target > 0)
    take(0.5 * now.stress / release_target, "the end (the SFUT's release taken as half way)");
  if (ls.failed && cs_.sfut.after_failure_time > 0)
    take(0.5 + 0.5 * (ls.t - ls.failure_time) / cs_.sfut.after_failure_time, "sfut.after_failure_time_s's end");
  return f;
}

}  // namespace gbdvib
