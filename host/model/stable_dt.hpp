// The stable time step of the explicit scheme: dt = s · 2/ω_max, with ω_max bounded from above
// by Gershgorin's theorem on M⁻¹K (the assembled small-strain stiffness over the lumped mass).
#pragma once
#include "host/model/model.hpp"

namespace gbdvib {

// Gershgorin bound: ω_max² ≤ max_rows Σ_cols |K_rc| / m_r (rad²/s²). joint_k_n > 0: every
// bond may become a crack face of normal stiffness k_n·A_c (the "joint" reading), so each bond
// counts with max(A, k_n·A_c) and the step stays stable after any rupture.
double omega_max_gershgorin(const HostModel& m, double joint_k_n = 0.0);
// The assembled small-strain stiffness at the reference configuration, as entries over the 2·n
// degrees of freedom (node n: 2n is x, 2n + 1 is y); entries of one place are not summed.
struct StiffnessEntry {
  int row, col;
  double value;  // N/m per m of thickness
};
std::vector<StiffnessEntry> stiffness_entries(const HostModel& m);
// ω_max by power iteration on M⁻¹K (for tests and benchmarks: how tight the bound is).
double omega_max_power(const HostModel& m, int iterations);
// dt = safety · 2/ω_max (s).
double stable_dt(const HostModel& m, double safety, double joint_k_n = 0.0);

}  // namespace gbdvib
