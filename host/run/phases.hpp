// The protocol's phases step by step (run.hpp's Phase: confining, loading, unloading, flight):
// what the engine is set to for each step (the confining load, the platens' rate), the
// protocol's measures of a step (axial strain over the height, stress over the loaded width),
// and the SFUT's release of its right face with its Release record and the baseline of what
// flies.
#pragma once
#include "host/case/case_spec.hpp"
#include "host/model/model.hpp"
#include "host/run/loop_state.hpp"
#include "host/run/protocol.hpp"
#include "kernels/engine.hpp"

namespace gbdvib {

class Phases {
 public:
  Phases(const CaseSpec& cs, const Constraints& bc, const HostModel& model, Engine& engine, LoopState& ls, double dt);

  // The phase a run starts in: confining under a confining pressure, else loading.
  Phase first() const { return confined_ ? Phase::confining : Phase::loading; }
  double release_target() const { return release_target_; }  // Pa: the SFUT's release stress

  // The settings for the step from t to t + dt, at its midpoint: the confining load on the
  // engine, the change from confining to loading once the pressure has been held. Returns the
  // platens' rate, a fraction of full speed (loading.platen_velocity_m_s): the start's ramp times
  // the approach's.
  double begin_step();
  // The running peak of the axial stress, over the forces of the step just computed.
  void track_peak();
  // SFUT: whether the right face is released at this step. Once near the target the platen
  // stress is checked at every step (not at the `last`, whose advance is not kept); when it reaches the
  // target, the face is free from this step's update on, and the dynamic phase's damping too;
  // with sfut.release_speed_m_s > 0 its x holds become a wall that moves out at that speed and
  // only pushes: each node leaves it when the wall would have to pull it.
  bool release_now(bool last);
  // Whether release_now() may release at this step (an SFUT near its release stress, before it).
  bool release_possible() const { return sfut_ && !ls_.release.done && ls_.near_release; }
  // The row of a sampled step, at its start (t, the platen displacement); its phase is the loop's.
  SeriesRow row_of(const Sample& s) const;
  // The step is taken at `scale`: the platen displacement, the time, the step count move on.
  void step_taken(double scale);
  // After the sample of `step` (released_now: the face was released at it): the Release record,
  // the unloading phase (the row's too), the first frame, where the energy is at the release;
  // before the release, whether the stress is near the target (90 % of it); the end of the
  // approach, at the first sample whose stress reaches loading.approach_stress_MPa.
  void after_sample(SeriesRow& row, bool released_now, long long step);

 private:
  const CaseSpec& cs_;
  const Constraints& bc_;
  const HostModel& model_;
  Engine& engine_;
  LoopState& ls_;
  const double dt_;
  void set_wall_speed();  // the retreating wall's nodes move out at sfut.release_speed_m_s
  // The approach's factor on the loading speed at time tm: approach / loading speed until the
  // approach ends, then down to 1 over loading.ramp_time_s; 1 without an approach.
  double approach_scale(double tm) const;

  const bool sfut_, retreating_wall_, confined_;
  const double release_target_, confining_end_;
  std::vector<std::uint8_t> wall_;  // the held masks with the face as a retreating wall
  bool wall_moving_ = false;        // its speed is on the engine
  bool confining_masks_set_ = false;  // a hydrostatic stage's masks are on the engine
};

}  // namespace gbdvib
