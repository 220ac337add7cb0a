#include "host/run/energy_guard.hpp"

#include <algorithm>
#include <cstdio>

namespace gbdvib {

namespace {
std::string sentence(const char* fmt, double a, double b) {
  char buf[400];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}
}  // namespace

EnergyVerdict check_energy(const EnergyAccounts& e, double floor, bool negative_elements, double band) {
  EnergyVerdict v;
  const double scale = std::max(e.W, e.U + e.K);
  const double limit = std::max(band * scale, floor);
  const auto fault = [&](EnergyFault f, double amount, const char* fmt) {
    v.fault = f;
    v.amount = amount;
    v.fraction = scale > 0 ? amount / scale : 0.0;
    v.text = sentence(fmt, amount, 100 * v.fraction);
    return v;
  };
  // An instability first: it drives every account (D too) wild.
  const double excess = e.U + e.K_half + e.D + e.R - e.W;
  if (excess > limit)
    return fault(EnergyFault::created, excess,
                 "the energy exceeds the work put in by %.4g J/m (%.3g %% of the energy scale): energy created");
  // An account that can only grow has turned negative: the law that books into it is wrong.
  if (!negative_elements && e.R < -limit)
    return fault(EnergyFault::negative_rupture, e.R,
                 "the rupture account R is negative (%.4g J/m, %.3g %% of the energy scale): ruptures "
                 "released more energy than their elements held");
  if (e.D < -limit)
    return fault(EnergyFault::negative_dissipation, e.D,
                 "the dissipation account D is negative (%.4g J/m, %.3g %% of the energy scale): damping "
                 "or crack-face friction put energy in");
  // K lags by half a step (at the first step it is 0 while the platen nodes already move), so
  // the deficit is taken with the larger of the two kinetic energies, as the excess is. In the
  // first steps of a sudden start the balance's half-step offsets are of the order of W itself
  // (measured: 10–16 % of W at steps 2–3 of a 4 × 2 mm specimen); the check starts once the work
  // put in is 1000 floors, the energy of about 3 % of the smallest rupture strain.
  const double deficit = e.W - (e.U + std::max(e.K, e.K_half) + e.D + e.R);
  if (deficit > limit && e.W > 1000 * floor)
    return fault(EnergyFault::destroyed, deficit,
                 "the work put in exceeds U + K + D + R by %.4g J/m (%.3g %% of the energy scale): energy "
                 "destroyed (an element lost energy that no account booked)");
  return v;
}

}  // namespace gbdvib
