// The host's cell-by-cell strain energy (host/model/cell_energy.hpp) against the engine's own sum, an
// independent computation (the kernels' EnergyOnly pass): on perturbed triangle and quad
// specimens with random ruptured bonds and angles, closed crack faces with shear forces, λ of
// both signs (μ 0.2 and 0.3), and both crack-face normal laws.
#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "host/model/cell_energy.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;
using gbdvib::testing::material;
using gbdvib::testing::model_of;

namespace {

struct Case {
  CellShape shape;
  double mu;
  NormalContact normal;
};

// A state with a fifth of the bonds and angles ruptured (seeded), positions moved by up to
// 0.2 % of the mesh size (so about half the ruptured bonds are closed faces), and random shear
// forces on the faces.
StateSnapshot damaged(const HostModel& m, unsigned seed) {
  StateSnapshot s = gbdvib::testing::perturbed(m, 4e-6, seed);
  std::mt19937_64 rng(seed + 17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t cell = 0, nbond = 0;
  for (const CellBlockHost* b : m.blocks()) {
    const int bits = b->bonds_per_cell() + (b->N == 3 ? 3 : 4);  // bonds, then angles
    for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
      std::uint32_t mask = 0;
      for (int k = 0; k < bits; ++k)
        if (u(rng) < 0.2) mask |= 1u << k;
      s.rupture_mask[cell] = mask;
    }
    nbond += b->ncell * std::size_t(b->bonds_per_cell());
  }
  s.shear_force.resize(nbond);
  for (double& f : s.shear_force) f = (u(rng) - 0.5) * 2e3;  // N per m
  return s;
}

}  // namespace

TEST(CellEnergy, SumIsTheEnginesStrainEnergy) {
  for (const Case& k : {Case{CellShape::triangle, 0.2, NormalContact::bond}, Case{CellShape::triangle, 0.3, NormalContact::joint},
                        Case{CellShape::quad, 0.2, NormalContact::joint}, Case{CellShape::quad, 0.3, NormalContact::bond}}) {
    // ε_r, ε_θ large: the engine's force pass ruptures nothing more
    const HostModel m = model_of(mesh_rectangle(0.012, 0.008, 0.002, k.shape), material(k.mu, 0.5, 3.0));
    GrainBoundary gb;
    gb.normal_contact = k.normal;
    gb.k_s = 1e12;
    EngineOptions o;
    o.dt = 1e-8;
    o.contact = contact_law(gb);
    auto e = make_engine(m, Constraints{}, o);
    e->set_state(damaged(m, 5));
    ASSERT_TRUE(e->crack_faces_active());
    e->compute_forces();
    const StateSnapshot st = e->current_state(0, 0.0);
    const std::vector<double> cells = cell_strain_energy(m, st, gb, true);
    const double host = std::accumulate(cells.begin(), cells.end(), 0.0);
    const double engine = e->advance_sampled(1.0).strain_energy;
    ASSERT_GT(engine, 0.0);
    // summed in another order: a few ulps per cell
    EXPECT_NEAR(host, engine, 1e-12 * engine) << "shape " << int(k.shape) << " mu " << k.mu;
    // the faces matter: without them the sum is smaller (closed faces hold energy)
    const std::vector<double> bare = cell_strain_energy(m, st, gb, false);
    EXPECT_LT(std::accumulate(bare.begin(), bare.end(), 0.0), host * (1 - 1e-6));
  }
}

TEST(CellEnergy, IntactSpecimenWithoutFacesMatchesToo) {
  const HostModel m = model_of(mesh_rectangle(0.010, 0.010, 0.002, CellShape::triangle), material(0.3, 0.5, 3.0));
  auto e = gbdvib::testing::free_engine(m);
  e->set_state(gbdvib::testing::perturbed(m, 4e-6, 3));
  ASSERT_FALSE(e->crack_faces_active());
  e->compute_forces();
  const StateSnapshot st = e->current_state(0, 0.0);
  const std::vector<double> cells = cell_strain_energy(m, st, GrainBoundary{}, false);
  const double engine = e->advance_sampled(1.0).strain_energy;
  EXPECT_NEAR(std::accumulate(cells.begin(), cells.end(), 0.0), engine, 1e-12 * engine);
}

TEST(CellEnergy, MismatchedStateThrows) {
  const HostModel m = model_of(mesh_rectangle(0.004, 0.004, 0.002, CellShape::triangle), material(0.2));
  StateSnapshot s = gbdvib::testing::perturbed(m, 0.0, 1);
  s.rupture_mask.pop_back();
  EXPECT_THROW(cell_strain_energy(m, s, GrainBoundary{}, false), std::invalid_argument);
}
