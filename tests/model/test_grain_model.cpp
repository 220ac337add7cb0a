// The grain model laid over a mesh: grain and interface cells, interface bonds across grains
// only, their frames and contact areas; the boundary length found in the interface cells adds
// up to the microstructure's boundary length.
#include <gtest/gtest.h>

#include <cmath>

#include "host/model/grain_model.hpp"
#include "host/grains/grain_stats.hpp"
#include "host/model/stable_dt.hpp"
#include "common/cell_layout.hpp"

using namespace gbdvib;

namespace {

CaseSpec granite_case(double aspect, double size_mm) {
  CaseSpec cs;
  cs.height = 0.030;
  cs.thickness = 0.020;
  cs.mesh_size = size_mm * 1e-3;
  Material q{"quartz", 20.26e9, 0.15, 2650, 2.4e-3, 1.92e-3}, f{"feldspar", 8.45e9, 0.2, 2600, 3.6e-3, 3.06e-3},
      b{"biotite", 7.11e9, 0.3, 2600, 4.1e-3, 3.28e-3};
  cs.minerals = {q, f, b};
  cs.mineral_fractions = {0.30, 0.45, 0.25};
  cs.grains.mean_size = 2.23e-3;
  cs.grains.aspect = aspect;
  cs.grains.seed = 3;
  return cs;
}

template <int N>
void check_block(const CellBlockHost& b, const HostModel& m, bool interface) {
  using T = CellTopology<N>;
  for (std::size_t c = 0; c < b.ncell; ++c) {
    const int* nd = &b.nodes[c * N];
    for (int k = 0; k < T::NB; ++k) {
      const bool across = m.node_grain[nd[T::bi(k)]] != m.node_grain[nd[T::bj(k)]];
      const bool flagged = interface && (b.iface[c] >> k & 1u);
      ASSERT_EQ(across, flagged) << "cell " << c << " bond " << k;  // interface bond ⇔ joins two grains
      if (flagged) {
        ASSERT_GT(b.Ac[c * T::NB + k], 0.0);
        // c_n² + c_s² = 1/A_c²: the boundary's (n, s) is an orthonormal frame
        const double cn = b.c_n[c * T::NB + k], cs = b.c_s[c * T::NB + k], ac = b.Ac[c * T::NB + k];
        ASSERT_NEAR((cn * cn + cs * cs) * ac * ac, 1.0, 1e-9);
      }
    }
  }
}

}  // namespace

TEST(GrainModel, InterfaceBondsJoinTwoGrainsAndOnlyThey) {
  for (double aspect : {1.0, 2.0}) {
    const CaseSpec cs = granite_case(aspect, 0.5);
    const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
    const GrainModel gm = build_case_model(cs, mesh);
    const HostModel& m = gm.model;
    EXPECT_GT(m.tri_if.ncell, 0u);
    EXPECT_GT(m.tri.ncell, 0u);
    EXPECT_EQ(m.num_cells(), mesh.num_cells());
    check_block<3>(m.tri, m, false);
    check_block<3>(m.tri_if, m, true);
  }
}

TEST(GrainModel, BoundaryLengthInInterfaceCellsMatchesTheGrains) {
  for (double aspect : {1.0, 2.0}) {
    const CaseSpec cs = granite_case(aspect, 0.25);
    const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
    const GrainModel gm = build_case_model(cs, mesh);
    const VoronoiInterfaces geo(gm.grains, gm.spec);
    const GrainStats st = grain_statistics(gm.grains, 3, cs.thickness, cs.height);
    VoronoiInterfaces g2(gm.grains, gm.spec);
    g2.set_node_grains(&gm.model.node_grain);
    double total = 0.0;
    const CellBlockHost& b = gm.model.tri_if;
    for (std::size_t c = 0; c < b.ncell; ++c) total += g2.boundary_length(mesh, &b.nodes[c * 3], 3);
    // Boundaries that graze a cell without separating its nodes are missed; a few % at most.
    EXPECT_NEAR(total / st.boundary_length, 1.0, 0.05) << "aspect " << aspect;
    std::printf("aspect %.1f: boundary length in interface cells %.2f mm, of the grains %.2f mm\n", aspect,
                total * 1e3, st.boundary_length * 1e3);
  }
}

TEST(GrainModel, InterfaceBondsTakeTheGrainBoundaryModulus) {
  // the cell reading: E_gb is the whole interface bond's modulus (the layer reading's effect on
  // the specimen is measured in tests/model/test_elasticity.cpp)
  CaseSpec cs = granite_case(1.0, 0.5);
  cs.grain_boundary.stiffness = BoundaryStiffness::cell;
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
  const HostModel m = build_case_model(cs, mesh).model;
  const CellBlockHost& b = m.tri_if;
  for (std::size_t c = 0; c < b.ncell; ++c)
    for (int k = 0; k < 3; ++k) {
      const int i = b.nodes[c * 3 + CellTopology<3>::bi(k)], j = b.nodes[c * 3 + CellTopology<3>::bj(k)];
      const Material& mi = cs.minerals[m.grain_mineral[m.node_grain[i]]];
      Material expect = mi;
      if (b.iface[c] >> k & 1u) {
        expect.E = cs.grain_boundary.E;
        expect.mu = 0.5 * (mi.mu + cs.minerals[m.grain_mineral[m.node_grain[j]]].mu);
      }
      ASSERT_DOUBLE_EQ(b.A[c * 3 + k], bond_A(expect, b.volume[c], 3, b.l0[c * 3 + k]));
    }
}

TEST(GrainModel, StableStepBoundCoversInterfaceCells) {
  const CaseSpec cs = granite_case(1.0, 0.5);
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
  const HostModel m = build_case_model(cs, mesh).model;
  const double wg = omega_max_gershgorin(m), wp = omega_max_power(m, 3000);
  EXPECT_GE(wg, wp * (1 - 1e-9));
  EXPECT_LT(wg, 2.0 * wp);
  // the joint reading of k_n can only raise the bound
  EXPECT_GE(omega_max_gershgorin(m, 1e20), wg);
}

TEST(GrainModel, ContactStressReadings) {
  // force: c_n A_c = |e0·n| and c_s A_c = |e0·s|, the direction cosines of a unit vector in the
  // boundary's frame (their squares add to 1); traction: one more |e0·n| on each (the bar's
  // stress resolved on the oblique cut), so c_n A_c = (e0·n)², c_s A_c = |e0·n||e0·s|.
  CaseSpec cs = granite_case(1.0, 0.5);
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, CellShape::triangle);
  const HostModel f = build_case_model(cs, mesh).model;
  cs.grain_boundary.contact_stress = ContactStress::traction;
  const HostModel t = build_case_model(cs, mesh).model;
  int bonds = 0, grazing = 0;
  for (std::size_t c = 0; c < f.tri_if.ncell; ++c)
    for (int k = 0; k < 3; ++k) {
      if (!(f.tri_if.iface[c] >> k & 1u)) continue;
      const std::size_t i = c * 3 + k;
      const double Ac = f.tri_if.Ac[i], cn = f.tri_if.c_n[i] * Ac, cs_ = f.tri_if.c_s[i] * Ac;
      ASSERT_NEAR(cn * cn + cs_ * cs_, 1.0, 1e-12);
      ASSERT_EQ(t.tri_if.Ac[i], Ac);
      ASSERT_NEAR(t.tri_if.c_n[i] * Ac, cn * cn, 1e-12);
      ASSERT_NEAR(t.tri_if.c_s[i] * Ac, cn * cs_, 1e-12);
      ++bonds;
      grazing += cn < 0.5;  // within 30° of the boundary: the readings differ by 2× and more
    }
  EXPECT_GT(bonds, 100);
  EXPECT_GT(grazing, 0);
  // cell: (c_n, c_s) √V is the boundary's unit normal n itself (the cell's stress is resolved on
  // it), so |e0·n| formed from it and the bond's own nodes is the force reading's c_n A_c
  cs.grain_boundary.contact_stress = ContactStress::cell;
  const HostModel cl = build_case_model(cs, mesh).model;
  for (std::size_t c = 0; c < f.tri_if.ncell; ++c)
    for (int k = 0; k < 3; ++k) {
      if (!(f.tri_if.iface[c] >> k & 1u)) continue;
      const std::size_t i = c * 3 + k;
      const double rv = std::sqrt(cl.tri_if.volume[c]);
      const double nx = cl.tri_if.c_n[i] * rv, ny = cl.tri_if.c_s[i] * rv;
      ASSERT_NEAR(nx * nx + ny * ny, 1.0, 1e-12);
      const int a = cl.tri_if.nodes[3 * c + CellTopology<3>::bi(k)], b = cl.tri_if.nodes[3 * c + CellTopology<3>::bj(k)];
      const double ex = cl.x[b] - cl.x[a], ey = cl.y[b] - cl.y[a], l0 = std::hypot(ex, ey);
      ASSERT_NEAR(std::abs(ex * nx + ey * ny) / l0, f.tri_if.c_n[i] * f.tri_if.Ac[i], 1e-12);
    }
}
