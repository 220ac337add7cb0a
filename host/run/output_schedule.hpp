// What a run writes while it runs, and when: the rows of timeseries.csv; snapshots and failure
// pictures at its events (release, post_peak, failure, end) and snapshots at intervals of
// steps, strain or time, and the SFUT's frames after its release; checkpoints at their interval
// and when a signal ends the run (the signals are recorded from the moment files are written).
// With no output folder it writes nothing and keeps only the rows.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "host/analysis/fragments.hpp"
#include "host/case/case_spec.hpp"
#include "host/io/snapshots.hpp"
#include "host/model/model.hpp"
#include "host/run/loop_state.hpp"
#include "host/run/run_output.hpp"
#include "kernels/engine.hpp"

namespace gbdvib {

class OutputSchedule {
 public:
  // A restart (opt.restart) writes the rows up to its checkpoint again: timeseries.csv is then
  // the same bytes as an uninterrupted run's. `digest` identifies the case in the checkpoints.
  OutputSchedule(const CaseSpec& cs, const RunOptions& opt, const HostModel& model, const Engine& engine,
                 LoopState& ls, const FragmentOptions& fo, std::string digest);

  bool files() const { return files_; }
  // The path of one of the run's files ("" when none are written).
  std::string path(const std::string& name) const;
  const SeriesRow& latest() const { return now_; }  // the latest row

  // A sampled row: timeseries.csv, the loop state's series, the latest row.
  void row(const SeriesRow& r);
  // An event's snapshot (with output.snapshot_events; an "interval" always) and its failure
  // picture (with output.pictures; not at an "interval"), of the current state.
  void event(const char* name);
  // After each sample: the post_peak candidate, a snapshot per output.snapshot_every_strain.
  void after_sample(const SeriesRow& row, bool past_peak);
  // Writes the post_peak candidate, if there is one (the specimen has failed, or the run ended).
  void decide_post_peak();
  // Between steps: snapshots at intervals of steps or time, else the SFUT's frames after the
  // release; a checkpoint at its interval.
  void between_steps();
  // The signal recorded (or the tests' interrupt_at_step reached) after this step, else 0.
  int interrupted() const;
  void checkpoint();
  void flush() { series_.flush(); }

 private:
  // Records the signals and makes the output folder; the time series' path.
  std::string open_folder();
  void write_event(const char* name, const StateSnapshot& st, const SnapshotMeta& meta);

  const CaseSpec& cs_;
  const RunOptions& opt_;
  const HostModel& model_;
  const Engine& engine_;
  LoopState& ls_;
  const FragmentOptions fo_;
  const std::string digest_;
  const bool files_;
  const double frame_dt_;  // s: the SFUT's frames after the release, for the animation
  SeriesWriter series_;
  std::unique_ptr<SnapshotWriter> snaps_;
  SeriesRow now_{};
  // The post_peak event is decided after the peak: the candidate is the first sample 3 % below
  // the running peak once 0.5 % of the cells hold a rupture (a few grazing interface bonds fail
  // at a small stress, and the early loading wave would pass for a peak without it); a later
  // rise above that peak drops it (it was a dip on the way up); it is written when the stress
  // falls to stop.post_peak_fraction of the peak, or when the run ends. Not in the checkpoint:
  // a run restarted between the two takes its first sample below 97 % of the peak as the
  // candidate.
  bool pp_candidate_ = false;
  double pp_peak_ = 0.0;
  std::optional<StateSnapshot> pp_state_;
  SnapshotMeta pp_meta_;
};

}  // namespace gbdvib
