#include "host/run/output_schedule.hpp"

#include <cmath>
#include <csignal>
#include <filesystem>
#include <utility>

#include "host/analysis/failure_band.hpp"
#include "host/pictures/failure_picture.hpp"
#include "host/run/checkpoint.hpp"
#include "host/run/interrupt.hpp"

namespace gbdvib {

OutputSchedule::OutputSchedule(const CaseSpec& cs, const RunOptions& opt, const HostModel& model,
                               const Engine& engine, LoopState& ls, const FragmentOptions& fo, std::string digest)
    : cs_(cs),
      opt_(opt),
      model_(model),
      engine_(engine),
      ls_(ls),
      fo_(fo),
      digest_(std::move(digest)),
      files_(!opt.out_dir.empty()),
      frame_dt_(cs.sfut.after_failure_time > 0 ? cs.sfut.after_failure_time / 50 : 2e-5),
      series_(open_folder()) {
  for (const SeriesRow& r : ls.series) series_.row(r);
  const bool want_snapshots = files_ && (cs.snapshot_every_steps > 0 || cs.snapshot_every_strain > 0 ||
                                         cs.snapshot_every_time > 0 || cs.snapshot_events ||
                                         cs.test == TestKind::sfut);
  if (want_snapshots)
    snaps_ = std::make_unique<SnapshotWriter>(path("snapshots.h5"), path("snapshots.xdmf"), model,
                                              opt.restart.empty() ? -1 : ls.step);
  if (snaps_) snaps_->set_case_name(cs.name);
  if (!ls.series.empty()) now_ = ls.series.back();
}

std::string OutputSchedule::open_folder() {
  // From here on files are written: a signal is recorded and ends the loop with a checkpoint.
  if (opt_.handle_signals) record_interrupts();
  if (files_) std::filesystem::create_directories(opt_.out_dir);
  return path("timeseries.csv");
}

std::string OutputSchedule::path(const std::string& name) const {
  return files_ ? opt_.out_dir + "/" + name : std::string();
}

void OutputSchedule::row(const SeriesRow& r) {
  series_.row(r);
  ls_.series.push_back(r);
  now_ = r;
}

void OutputSchedule::write_event(const char* name, const StateSnapshot& st, const SnapshotMeta& meta) {
  if (snaps_ && (cs_.snapshot_events || std::string(name) == "interval")) snaps_->write(st, meta);
  if (cs_.pictures && std::string(name) != "interval") {
    FailurePictureOptions po;
    po.case_name = cs_.name;
    // the burst's ejected pieces, by the run's own threshold; other tests have no free face
    po.fragments = fo_;
    po.mark_ejected = cs_.test == TestKind::sfut;
    po.band_width = failure_band_width(model_, specimen_box(model_));  // as the run's figures read it
    draw_failure_png(path(failure_picture_name(name, st.step)), model_, st, meta, po);
  }
}

void OutputSchedule::event(const char* name) {
  if (!files_) return;
  write_event(name, engine_.current_state(ls_.step, ls_.t), SnapshotMeta{name, now_.strain, now_.stress});
}

void OutputSchedule::after_sample(const SeriesRow& row, bool past_peak) {
  if (!ls_.post_peak_event) {
    if (pp_candidate_ && ls_.peak > pp_peak_) {  // risen past that peak: it was not the peak
      pp_candidate_ = false;
      pp_state_.reset();
    }
    if (!pp_candidate_ && past_peak && row.stress < 0.97 * ls_.peak &&
        double(row.broken_cells) >= 0.005 * double(model_.num_cells())) {
      pp_candidate_ = true;
      pp_peak_ = ls_.peak;
      pp_meta_ = SnapshotMeta{"post_peak", row.strain, row.stress};
      if (files_) pp_state_ = engine_.current_state(ls_.step, ls_.t);
    }
  }
  if (cs_.snapshot_every_strain > 0 && row.strain >= ls_.next_snapshot_strain) {
    event("interval");
    ls_.next_snapshot_strain =
        (std::floor(row.strain / cs_.snapshot_every_strain) + 1) * cs_.snapshot_every_strain;
  }
}

void OutputSchedule::decide_post_peak() {
  if (!pp_candidate_ || ls_.post_peak_event) return;
  ls_.post_peak_event = true;
  if (files_ && pp_state_) write_event("post_peak", *pp_state_, pp_meta_);
  pp_state_.reset();
}

void OutputSchedule::between_steps() {
  if ((cs_.snapshot_every_steps > 0 && ls_.step % cs_.snapshot_every_steps == 0) ||
      (cs_.snapshot_every_time > 0 && ls_.t >= ls_.next_snapshot_time)) {
    event("interval");
    if (cs_.snapshot_every_time > 0)
      while (ls_.next_snapshot_time <= ls_.t) ls_.next_snapshot_time += cs_.snapshot_every_time;
  } else if (cs_.test == TestKind::sfut && ls_.release.done && ls_.t >= ls_.next_frame_time &&
             cs_.snapshot_every_steps == 0) {
    event("interval");  // the unloading phase's frames, for the animation
    ls_.next_frame_time += frame_dt_;
  }
  if (cs_.checkpoint_every_steps > 0 && ls_.step % cs_.checkpoint_every_steps == 0) checkpoint();
}

int OutputSchedule::interrupted() const {
  if (opt_.handle_signals && interrupt_signal() != 0) return interrupt_signal();
  if (opt_.interrupt_at_step > 0 && ls_.step == opt_.interrupt_at_step) return SIGINT;
  return 0;
}

void OutputSchedule::checkpoint() {
  if (!files_) return;
  series_.flush();
  engine_.peak(ls_.peak, ls_.strain_at_peak);
  write_checkpoint(path("checkpoint.h5"), digest_, engine_.checkpoint(ls_.step, ls_.t), ls_);
}

}  // namespace gbdvib
