// Shared test fixtures: small meshed specimens, models with one material, and an engine
// without platens whose state the test sets directly.
#pragma once
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "host/mesh/mesh.hpp"
#include "host/model/model.hpp"
#include "host/run/protocol.hpp"
#include "kernels/engine.hpp"

namespace gbdvib::testing {

inline Material material(double mu, double eps_r = 3.6e-3, double eps_theta = 3.06e-3) {
  Material m;
  m.E = 8.45e9;
  m.mu = mu;
  m.rho = 2600;
  m.eps_r = eps_r;
  m.eps_theta = eps_theta;
  return m;
}

inline HostModel model_of(const Mesh& mesh, const Material& m) {
  return build_model(mesh, {m}, std::vector<std::uint8_t>(mesh.num_cells(), 0));
}

inline std::unique_ptr<Engine> free_engine(const HostModel& m, double dt = 1e-8, double damping = 0.0,
                                           Precision p = Precision::f64) {
  EngineOptions o;
  o.dt = dt;
  o.damping = damping;
  o.precision = p;
  return make_engine(m, Constraints{}, o);
}

inline StateSnapshot at_rest(const HostModel& m, const std::vector<double>& x, const std::vector<double>& y) {
  StateSnapshot s;
  s.x = x;
  s.y = y;
  s.vx.assign(x.size(), 0.0);
  s.vy.assign(x.size(), 0.0);
  s.rupture_mask.assign(m.num_cells(), 0);
  return s;
}

// Reference positions moved by a random displacement of up to `amp` (m) per component.
inline StateSnapshot perturbed(const HostModel& m, double amp, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  std::vector<double> x = m.x, y = m.y;
  for (std::size_t n = 0; n < x.size(); ++n) {
    x[n] += u(rng);
    y[n] += u(rng);
  }
  return at_rest(m, x, y);
}

// Strain energy of the engine's current state (J per m); advances the engine by one step of
// dt, so call it on an engine used for evaluation only.
inline double strain_energy(Engine& e) {
  e.compute_forces();
  return e.advance_sampled(1.0).strain_energy;
}

}  // namespace gbdvib::testing
