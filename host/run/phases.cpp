#include "host/run/phases.hpp"

#include <algorithm>

#include "common/held_bits.hpp"
#include "host/model/cell_energy.hpp"

namespace gbdvib {

Phases::Phases(const CaseSpec& cs, const Constraints& bc, const HostModel& model, Engine& engine, LoopState& ls,
               double dt)
    : cs_(cs),
      bc_(bc),
      model_(model),
      engine_(engine),
      ls_(ls),
      dt_(dt),
      sfut_(cs.test == TestKind::sfut),
      retreating_wall_(sfut_ && cs.sfut.release_speed > 0.0),
      confined_(cs.test == TestKind::confined_compression && cs.confining_pressure > 0.0),
      release_target_(cs.sfut.release_fraction * cs.sfut.reference_ucs),
      confining_end_(cs.confining_ramp_time + cs.confining_hold_time) {
  if (retreating_wall_) wall_ = held_masks_with_retreating_wall(bc_);
}

void Phases::set_wall_speed() {
  std::vector<double> vx = bc_.vx;
  for (std::size_t k = 0; k < bc_.held.size(); ++k)
    if (wall_[k] & held_bits::x_wall) vx[k] = cs_.sfut.release_speed;  // outward, +x
  engine_.set_held_velocities(vx, bc_.vy);
  wall_moving_ = true;
}

double Phases::begin_step() {
  const double tm = ls_.t + 0.5 * dt_;
  // After a restart past the release: the wall's speed is the case's, not in the checkpoint
  // (the masks, with the nodes that have left the wall, are).
  if (retreating_wall_ && ls_.release.done && !wall_moving_) set_wall_speed();
  if (confined_) engine_.set_load_scale(std::min(1.0, tm / cs_.confining_ramp_time));
  // A hydrostatic stage frees the top face of the platen in y until the platen starts (the masks
  // are the same at every step of the stage, so a restart inside it sets them again).
  const bool hydrostatic = !bc_.confining_mask.empty();
  if (hydrostatic && ls_.phase == Phase::confining && !confining_masks_set_) {
    engine_.set_held_masks(bc_.confining_mask);
    confining_masks_set_ = true;
  }
  if (ls_.phase == Phase::confining && ls_.t >= confining_end_) {
    ls_.phase = Phase::loading;
    ls_.t_load0 = ls_.t;
    if (hydrostatic) engine_.set_held_masks(bc_.mask);
  }
  return ls_.phase == Phase::confining ? 0.0 : ramp_scale(cs_, tm - ls_.t_load0) * approach_scale(tm);
}

double Phases::approach_scale(double tm) const {
  if (!(cs_.approach_velocity > 0)) return 1.0;
  const double fast = cs_.approach_velocity / cs_.platen_velocity;
  if (!ls_.approach.done) return fast;
  // Slowing down as the start sped up: linearly over ramp_time, so the change sends no wave.
  const double s = cs_.ramp_time > 0 ? std::clamp((tm - ls_.approach.time) / cs_.ramp_time, 0.0, 1.0) : 1.0;
  return fast + (1.0 - fast) * s;
}

void Phases::track_peak() {
  engine_.track_peak(bc_.stress_sign * 0.5 / bc_.loaded_width, -bc_.stress_sign * ls_.disp / cs_.height);
}

bool Phases::release_now(bool last) {
  if (last || !release_possible()) return false;
  double top, bottom;
  engine_.platen_forces(top, bottom);
  if (bc_.stress_sign * 0.5 * (top - bottom) / bc_.loaded_width < release_target_) return false;
  if (retreating_wall_) {
    engine_.set_held_masks(wall_);
    set_wall_speed();
  } else {
    engine_.set_held_masks(held_masks_after_release(bc_));
  }
  engine_.set_damping(cs_.sfut.damping_after_release);
  return true;
}

SeriesRow Phases::row_of(const Sample& s) const {
  SeriesRow row{ls_.t, -bc_.stress_sign * ls_.disp / cs_.height + 0.0,
                bc_.stress_sign * 0.5 * (s.top_force - s.bottom_force) / bc_.loaded_width, s.broken_bonds,
                s.broken_angles, s.strain_energy, s.kinetic_energy, s.external_work,
                s.damping_dissipation, s.rupture_energy, s.intra_tensile, s.intra_shear,
                s.inter_tensile, s.inter_shear};
  row.phase = ls_.phase;
  row.broken_cells = s.broken_cells;
  return row;
}

void Phases::step_taken(double scale) {
  ls_.disp += bc_.top_velocity * scale * dt_;
  ls_.t += dt_;
  ++ls_.step;
}

void Phases::after_sample(SeriesRow& row, bool released_now, long long step) {
  if (released_now) {
    ls_.release = Release{true, step, row.time, row.stress, row.strain, row.U};
    ls_.phase = row.phase = Phase::unloading;
    ls_.next_frame_time = ls_.t;
    // The baseline of the account of what flies: where the energy is at the release.
    const EngineCheckpoint at = engine_.checkpoint(ls_.step, ls_.t);
    ls_.release_cell_strain = cell_strain_energy(model_, at.state, cs_.grain_boundary, at.crack_faces);
    ls_.release_cell_rupture = at.rupture_energy;
    ls_.release_cell_friction = at.friction;
    ls_.peak_cell_strain = ls_.release_cell_strain;
  }
  if (sfut_ && !ls_.release.done && row.stress >= 0.9 * release_target_) ls_.near_release = true;
  if (cs_.approach_velocity > 0 && !ls_.approach.done && ls_.phase == Phase::loading &&
      row.stress >= cs_.approach_stress)
    ls_.approach = Approach{true, step, ls_.t, row.stress, row.strain, row.broken_bonds + row.broken_angles};
}

}  // namespace gbdvib
