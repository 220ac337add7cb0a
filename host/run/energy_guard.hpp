// The energy guard (docs/model.md, "Time integration"): at each sample the accounts of the
// energy balance W = U + K + D + R must close within a band; a run whose accounts leave it, in
// either direction, is stopped (exit code 3) with the account that is wrong named. Energy
// created is an instability (a blow-up); energy destroyed, or an account that turns negative,
// is a law that books energy it never had (the negative-λ hinge did: rupture energy down to
// −48,000 J/m while the run ended "completed").
#pragma once
#include <string>

namespace gbdvib {

struct EnergyAccounts {
  double W = 0;       // external work on the body (J per m)
  double U = 0;       // strain energy of intact bonds, angles and closed crack faces
  double K = 0;       // kinetic energy of the balance, ½ m v(n−½)·v(n+½)
  double K_half = 0;  // ½ m v(n+½)², which grows without bound in an instability
  double D = 0;       // damping and crack-face friction dissipation
  double R = 0;       // energy released by ruptures
};

enum class EnergyFault { none, created, destroyed, negative_rupture, negative_dissipation };

struct EnergyVerdict {
  EnergyFault fault = EnergyFault::none;
  double amount = 0;    // J per m: the excess, the deficit, or the negative account
  double fraction = 0;  // the amount over the scale max(W, U + K)
  std::string text;     // one sentence naming the account; empty when none
};

// The band: 5 % of max(W, U + K), about twice the largest balance error measured over whole
// runs (2.7 %, a granite UCS at 0.5 mm; docs/model.md), and never below `floor` (J per m), the
// round-off scale of the specimen's energy.
constexpr double kEnergyBand = 0.05;

// negative_elements: the model has elements whose energy can be negative (angles of λ < 0,
// μ > 0.25); their release books negative energy into R legitimately, so R < 0 alone is then
// no fault (the balance checks remain).
EnergyVerdict check_energy(const EnergyAccounts& e, double floor, bool negative_elements = false,
                           double band = kEnergyBand);

}  // namespace gbdvib
