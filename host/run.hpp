// Runs one case: mesh → model → platens → engine → time loop with sampling, end criteria and
// the blow-up guard → timeseries.csv, summary.json, final_state.h5 (or last_good_state.h5).
#pragma once
#include <string>
#include <vector>

#include "case_spec.hpp"

namespace gbdvib {

struct SeriesRow {
  double time, strain, stress;  // s, 1, Pa (positive in the test's loading sense)
  long long broken_bonds, broken_angles;
  double U, K, W, D, R;         // J per m: strain, kinetic, external work, damping (+ friction), rupture
  long long intra_tensile = 0, intra_shear = 0, inter_tensile = 0, inter_shear = 0;  // crack classes
};

struct RunResult {
  bool blew_up = false;
  std::string stop_reason;
  std::string diagnosis;        // the blow-up message, when blew_up
  std::vector<SeriesRow> series;
  double peak_stress = 0, strain_at_peak = 0;  // Pa, 1
  double youngs_modulus = 0;    // Pa
  std::string modulus_method;
  long long steps = 0;
  double dt = 0, dt_bound = 0;  // s: the step used; 2/ω_max from the Gershgorin bound
  std::size_t cells = 0, nodes = 0;
  double loop_wall_s = 0, wall_s = 0;
  double balance_error = 0;     // |W − (U + K + D + R)| / W at the end
  bool angle_kernel = true;
  std::string state_digest;     // FNV-1a of the final (or last good) state's bits
};

struct RunOptions {
  std::string out_dir;          // empty: no files written
  bool quiet = false;           // no progress line
  bool skip_angles = true;      // skip the angle kernel where every λ = 0
  bool skip_interfaces = true;  // no contact criterion in grain cells
  bool skip_crack_faces = true; // no crack-face arithmetic before the first rupture
};

// Exit-code meaning for the command line: 0 completed, 3 stopped by the blow-up guard.
RunResult run_case(const CaseSpec& cs, const RunOptions& opt);

}  // namespace gbdvib
