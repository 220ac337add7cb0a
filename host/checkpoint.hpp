// Checkpoints: the engine's whole evolving state and the time loop's own state in one HDF5
// file, written atomically (temporary file, fsync, rename) so that a crash or a kill during a
// write leaves the previous checkpoint as it was. A restart from it continues bit for bit.
#pragma once
#include <string>
#include <vector>

#include "kernels/engine.hpp"
#include "run.hpp"

namespace gbdvib {

// What the time loop carries from step to step besides the engine.
struct LoopState {
  long long step = 0;      // steps taken
  double t = 0, disp = 0;  // s; top platen displacement (m, signed)
  Phase phase = Phase::loading;
  double t_load0 = 0;      // s: when the platens started to move
  double peak = 0, strain_at_peak = 0;
  bool near_release = false;  // SFUT: close enough to check the release at every step
  bool released = false;
  long long release_step = 0;
  double release_time = 0, release_stress = 0, release_strain = 0, release_U = 0;
  // SFUT: per cell at the release, the strain energy, rupture energy and crack-face friction
  // (the baseline of the account of what flies, host/fragment_energy.hpp); empty before it.
  std::vector<double> release_cell_strain, release_cell_rupture, release_cell_friction;
  bool post_peak_event = false;  // the "post_peak" snapshot was taken
  bool failed = false;
  double failure_time = 0;
  double next_snapshot_strain = 0, next_snapshot_time = 0, next_frame_time = 0;
  long long bb = 0, ba = 0;
  std::vector<SeriesRow> series;
};

// case_digest identifies the resolved case; a checkpoint of another case is refused.
void write_checkpoint(const std::string& path, const std::string& case_digest, const EngineCheckpoint& e,
                      const LoopState& s);
void read_checkpoint(const std::string& path, const std::string& case_digest, EngineCheckpoint& e,
                     LoopState& s);

// What a checkpoint must match to be continued: the resolved case without its [stop] and
// [output] sections (a restart may run longer, or write other output; nothing else changes).
std::string restart_digest(const std::string& resolved_toml);

}  // namespace gbdvib
