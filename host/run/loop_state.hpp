// The time loop's own state (host/run/run.cpp): what it carries from step to step besides the
// engine's, and what a checkpoint keeps of it (host/run/checkpoint.hpp) for a restart.
#pragma once
#include <vector>

#include "host/run/run.hpp"

namespace gbdvib {

// What the time loop carries from step to step besides the engine.
struct LoopState {
  long long step = 0;      // steps taken
  double t = 0, disp = 0;  // s; top platen displacement (m, signed)
  Phase phase = Phase::loading;
  double t_load0 = 0;      // s: when the platens started to move
  double peak = 0, strain_at_peak = 0;
  bool near_release = false;  // SFUT: close enough to check the release at every step
  Release release;         // SFUT
  Approach approach;       // with loading.approach_velocity_m_s: where the platen began to slow
  // SFUT: per cell at the release, the strain energy, rupture energy and crack-face friction
  // (the baseline of the account of what flies, host/analysis/fragment_energy.hpp); empty before it.
  std::vector<double> release_cell_strain, release_cell_rupture, release_cell_friction;
  // Each cell's largest strain energy at the samples from the release on (J per m): the account's
  // reference while the loading goes on after the release.
  std::vector<double> peak_cell_strain;
  bool post_peak_event = false;  // the "post_peak" snapshot was taken
  bool failed = false;
  double failure_time = 0;
  double next_snapshot_strain = 0, next_snapshot_time = 0, next_frame_time = 0;
  long long bb = 0, ba = 0;
  std::vector<SeriesRow> series;
};

}  // namespace gbdvib
