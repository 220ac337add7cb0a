// Runs one case: mesh → model → constraints → engine → the protocol's phases with sampling,
// events, snapshots, checkpoints, end criteria and the blow-up guard → timeseries.csv,
// summary.json, final_state.h5 (or last_good_state.h5), snapshots.h5 + .xdmf, pictures.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"
#include "host/analysis/failure_band.hpp"
#include "host/analysis/fragment_energy.hpp"

namespace gbdvib {

// The phases of a run's protocol, in the order they come.
//   confining: the confining pressure ramps up and is held, the platens at rest;
//   loading:   the top platen moves (every test);
//   unloading: the SFUT after the release of the right face (damping after release);
//   flight:    the SFUT after failure, for sfut.after_failure_time.
enum class Phase { confining = 0, loading = 1, unloading = 2, flight = 3 };
const char* phase_name(Phase p);

struct SeriesRow {
  double time, strain, stress;  // s, 1, Pa (positive in the test's loading sense)
  long long broken_bonds, broken_angles;
  double U, K, W, D, R;         // J per m: strain, kinetic, external work, damping (+ friction), rupture
  long long intra_tensile = 0, intra_shear = 0, inter_tensile = 0, inter_shear = 0;  // crack classes
  Phase phase = Phase::loading;
  long long broken_cells = 0;   // cells with a ruptured bond or angle
  long long ejected_fragments = 0;  // SFUT after the release (host/analysis/fragments.hpp), else 0
  double ejected_mass = 0;      // kg per m
  double ejected_kinetic_energy = 0;  // J per m
  double flying_kinetic_energy = 0;   // J per m: every node moving out faster than the threshold
};

// The SFUT's release of its right face, at sfut.release_fraction of the reference UCS: whether
// it came, and the specimen's state at its step (the row of that step).
struct Release {
  bool done = false;
  long long step = 0;
  double time = 0, stress = 0, strain = 0;  // s, Pa, 1
  double strain_energy = 0;                 // U (J per m)
};

// The end of the approach (loading.approach_velocity_m_s): the first sample at which the axial
// stress reached loading.approach_stress_MPa, where the platen began to slow to its loading speed.
struct Approach {
  bool done = false;
  long long step = 0;
  double time = 0, stress = 0, strain = 0;  // s, Pa, 1
  long long broken_bonds = 0;  // bonds and angles ruptured by then (by the end if it never ended): 0 unless it went too far
};

// One headline number of a run, for summaries and study tables: name (with its unit in it,
// e.g. "peak_stress_MPa"), value in that unit.
struct HeadlineFigure {
  std::string name;
  double value;
};

struct RunResult {
  bool blew_up = false;
  int interrupted_by = 0;       // the signal (SIGINT, SIGTERM) that stopped the run, or 0
  std::string stop_reason;
  std::string diagnosis;        // the blow-up message, when blew_up
  std::vector<SeriesRow> series;
  double peak_stress = 0, strain_at_peak = 0;  // Pa, 1
  double youngs_modulus = 0;    // Pa
  std::string modulus_method;
  long long steps = 0;
  double time = 0;              // s: the simulated time of the state the run ended in (step `steps`)
  double dt = 0, dt_bound = 0;  // s: the step used; 2/ω_max from the Gershgorin bound
  std::size_t cells = 0, nodes = 0;
  double mesh_orientation_order = 0;  // host/mesh/mesh.hpp orientation_order: 0 isotropic, 1 a lattice
  double loop_wall_s = 0, wall_s = 0;
  // The nonlocal screen's record (kernels/nonlocal_screen.hpp): the averages the force passes took,
  // and the interface cells times the force passes; −1 without the screen.
  long long nonlocal_averages = -1, nonlocal_cell_passes = -1;
  double balance_error = 0;     // |W − (U + K + D + R)| / W at the end
  bool angle_kernel = true;
  std::string state_digest;     // FNV-1a of the final (or last good) state's bits
  Release release;              // SFUT: the release of the right face
  Approach approach;            // the end of the fast approach, with loading.approach_velocity_m_s
  // The energy of what flies at the end (host/analysis/fragment_energy.hpp): its pieces and how many
  // carry more kinetic energy than their reach held at the release. Only for an SFUT that
  // released and did not blow up (the account needs the cells' energies at the release).
  std::optional<FlyingEnergy> flying;
  // The straight band through the specimen that holds the most cracks of the final state
  // (host/analysis/failure_band.hpp), of width failure_band_width (m); none when nothing broke.
  std::optional<FailureBand> failure_band;
  double failure_band_width = 0;
  std::string restarted_from;   // the checkpoint this run continued, if any
  std::vector<HeadlineFigure> figures;  // the headline numbers, in a fixed order per test kind
};

struct RunOptions {
  std::string out_dir;          // empty: no files written
  bool quiet = false;           // no progress line
  bool skip_angles = true;      // skip the angle kernel where every λ = 0
  bool skip_interfaces = true;  // no contact criterion in grain cells
  bool skip_crack_faces = true; // no crack-face arithmetic in a cell without a ruptured bond
  // The step between samples as one tiled pass (kernels/fused_step.hpp; same bits), and its
  // tile size in cells: tests compare it with the unfused step on small tiles.
  bool fuse_step = true;
  int tile_cells = 2048;
  // The nonlocal tensile reading's screen: an exact average every this many steps, bounds between
  // (kernels/nonlocal_screen.hpp; same bits for any value); 0: the average everywhere every step.
  int nonlocal_refresh_steps = 64;
  std::string restart;          // a checkpoint.h5 of this case to continue from
  bool handle_signals = false;  // SIGINT/SIGTERM end the run with a checkpoint (the CLI sets it)
  long long interrupt_at_step = 0;  // > 0: behave as if SIGINT came after this step (tests)
};

// Exit-code meaning for the command line: 0 completed, 3 stopped by the blow-up guard,
// 128 + signal when interrupted.
RunResult run_case(const CaseSpec& cs, const RunOptions& opt);

struct StateSnapshot;
// FNV-1a over the bits of a state (positions, velocities, rupture masks, crack-face shear
// forces), as 16 hex digits: RunResult::state_digest, and what the benches compare.
std::string state_digest(const StateSnapshot& st);

}  // namespace gbdvib
