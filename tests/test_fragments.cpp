// Fragments over intact bonds on hand-made models: exact labels, the main body, an ejected
// fragment's speed and kinetic energy by hand, crack classes from hand-set masks, failure area.
#include <gtest/gtest.h>

#include <algorithm>

#include "host/fragments.hpp"
#include "kernels/cell_forces.hpp"
#include "kernels/cell_topology.hpp"
#include "test_util.hpp"

using namespace gbdvib;

namespace {

// Two blocks of cells joined by interface cells (all numbers chosen for hand arithmetic):
//
//   2 --- 3 --- 5 --- 7      grain A: nodes 0-3, triangles T0 (0,1,3), T1 (0,3,2)
//   |  T1/|  T3/|  Q0 |      grain B: nodes 4-7, quad Q0 (4,6,7,5)
//   | /T0 | /T2 |     |      interface triangles T2 (1,4,5), T3 (1,5,3) join them
//   0 --- 1 --- 4 --- 6
//
// Node n has mass n + 1 (kg per m); triangles have area 0.5e-6 m², the quad 1e-6 m².
// Masks in block order: T0, T1 | Q0 | T2, T3.
HostModel two_blocks() {
  HostModel m;
  m.x = {0, 1, 0, 1, 2, 2, 3, 3};
  m.y = {0, 0, 1, 1, 0, 1, 0, 1};
  for (double& v : m.x) v *= 1e-3;
  for (double& v : m.y) v *= 1e-3;
  for (int n = 0; n < 8; ++n) m.mass.push_back(n + 1.0);
  auto block = [](int N, std::vector<int> nodes, std::vector<double> volume) {
    CellBlockHost b;
    b.N = N;
    b.ncell = volume.size();
    b.nodes = std::move(nodes);
    b.volume = std::move(volume);
    return b;
  };
  m.tri = block(3, {0, 1, 3, 0, 3, 2}, {0.5e-6, 0.5e-6});
  m.quad = block(4, {4, 6, 7, 5}, {1e-6});
  m.tri_if = block(3, {1, 4, 5, 1, 5, 3}, {0.5e-6, 0.5e-6});
  m.quad_if = block(4, {}, {});
  // T2 (1,4,5): bonds (1,4) and (1,5) cross the boundary; T3 (1,5,3): (1,5) and (5,3).
  m.tri_if.iface = {0b011, 0b101};
  return m;
}

std::uint32_t bond(int b) { return 1u << b; }
std::uint32_t angle(int N, int a) { return 1u << (N * (N - 1) / 2 + a); }
std::uint32_t shear(int b) { return 1u << (shear_bit0 + b); }

// The cut that detaches grain A from grain B (two tensile, two shear failures on the
// boundary), isolates node 7 (quad bonds of its local node 2: (0,2), (1,2), (2,3)), and
// ruptures one angle in T0 and one in Q0 (which cut nothing).
std::vector<std::uint32_t> cut_masks() {
  return {angle(3, 0), 0u, bond(1) | bond(3) | bond(5) | angle(4, 4),
          bond(0) | bond(1) | shear(1), bond(0) | bond(2) | shear(2)};
}

StateSnapshot state_of(const HostModel& m, std::vector<std::uint32_t> broken) {
  StateSnapshot s = gbdvib::testing::at_rest(m, m.x, m.y);
  s.broken = std::move(broken);
  return s;
}

TEST(Fragments, LabelsOfTheCutBlocksAreExact) {
  const HostModel m = two_blocks();
  EXPECT_EQ(fragment_labels(m, std::vector<std::uint32_t>(5, 0u)), std::vector<int>(8, 0));
  EXPECT_EQ(fragment_labels(m, cut_masks()), (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 2}));
  // With the bond (1,4) of T2 intact again, the blocks hang together.
  std::vector<std::uint32_t> k = cut_masks();
  k[3] = bond(1) | shear(1);
  EXPECT_EQ(fragment_labels(m, k), (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 1}));
}

TEST(Fragments, LabelsFollowTheLowestNodeId) {
  // Every bond ruptured except those of T3 (1,5,3): nodes 1, 3, 5 form the component of node
  // 1, which comes after node 0's; every other node is alone.
  const HostModel m = two_blocks();
  const std::uint32_t all3 = 0b111, all4 = 0b111111;
  const std::vector<int> labels = fragment_labels(m, {all3, all3, all4, all3, 0u});
  EXPECT_EQ(labels, (std::vector<int>{0, 1, 2, 1, 3, 1, 4, 5}));
}

TEST(Fragments, EjectedFragmentSpeedAndKineticEnergyByHand) {
  const HostModel m = two_blocks();
  StateSnapshot s = state_of(m, cut_masks());
  // Grain A moves out of the face x+ (masses 1, 2, 3, 4): v_x 1, 2, 4, 5 m/s, v_y 0.5 m/s.
  s.vx = {1, 2, 4, 5, 0.1, -0.2, 0.3, -2};
  s.vy = {0.5, 0.5, 0.5, 0.5, 0, 0, 0, 0};
  FragmentOptions o;  // normal (1, 0), 1 m/s
  const FragmentStats f = analyse_fragments(m, s, o);
  EXPECT_EQ(f.fragments, 3);
  EXPECT_EQ(f.main_body_nodes, 3);  // grain B without node 7: masses 5 + 6 + 7
  EXPECT_DOUBLE_EQ(f.main_body_mass, 18.0);
  EXPECT_EQ(f.detached, 2);
  EXPECT_EQ(f.ejected, 1);
  EXPECT_DOUBLE_EQ(f.ejected_mass, 10.0);
  const double v_com = (1 * 1.0 + 2 * 2.0 + 3 * 4.0 + 4 * 5.0) / 10.0;  // 3.7 m/s
  EXPECT_DOUBLE_EQ(f.max_ejection_speed, v_com);
  EXPECT_DOUBLE_EQ(f.mean_ejection_speed, v_com);
  const double ke = 0.5 * (1 * 1.0 + 2 * 4.0 + 3 * 16.0 + 4 * 25.0) + 0.5 * 10.0 * 0.25;  // 79.75 J per m
  EXPECT_DOUBLE_EQ(f.ejected_kinetic_energy, ke);

  // Out of the face x−: node 7 alone (2 m/s) is ejected; grain A moves the other way.
  o.normal_x = -3.0;  // not unit: normalised
  const FragmentStats g = analyse_fragments(m, s, o);
  EXPECT_EQ(g.ejected, 1);
  EXPECT_DOUBLE_EQ(g.ejected_mass, 8.0);
  EXPECT_DOUBLE_EQ(g.max_ejection_speed, 2.0);
  EXPECT_DOUBLE_EQ(g.ejected_kinetic_energy, 0.5 * 8.0 * 4.0);

  // Below the threshold nothing is ejected, but the detached fragments still count.
  o.normal_x = 1.0;
  o.speed_threshold = 4.0;
  const FragmentStats h = analyse_fragments(m, s, o);
  EXPECT_EQ(h.ejected, 0);
  EXPECT_EQ(h.detached, 2);
  EXPECT_EQ(h.ejected_mass, 0.0);
  EXPECT_EQ(h.ejected_kinetic_energy, 0.0);
  EXPECT_DOUBLE_EQ(h.max_ejection_speed, v_com);
}

TEST(Fragments, MainBodyTieGoesToTheLowestLabel) {
  HostModel m = two_blocks();
  m.mass = {2, 2, 2, 2, 4, 2, 2, 100};  // grain A 8, grain B without node 7: 8, node 7 alone 100
  const FragmentStats f = analyse_fragments(m, state_of(m, cut_masks()), FragmentOptions{});
  EXPECT_EQ(f.main_body_nodes, 1);
  EXPECT_DOUBLE_EQ(f.main_body_mass, 100.0);
  m.mass[7] = 1;
  const FragmentStats g = analyse_fragments(m, state_of(m, cut_masks()), FragmentOptions{});
  EXPECT_EQ(g.main_body_nodes, 4);  // label 0 (grain A) and label 1 weigh 8 each
  EXPECT_DOUBLE_EQ(g.main_body_mass, 8.0);
}

TEST(Fragments, CrackClassesFromHandSetMasks) {
  const HostModel m = two_blocks();
  const CrackCounts k = count_cracks(m, cut_masks());
  EXPECT_EQ(k.intra_tensile, 3);  // Q0's three bonds
  EXPECT_EQ(k.intra_shear, 2);    // the angles of T0 and Q0
  EXPECT_EQ(k.inter_tensile, 2);  // (1,4) of T2, (1,5) of T3
  EXPECT_EQ(k.inter_shear, 2);    // (1,5) of T2, (5,3) of T3
  const FragmentStats f = analyse_fragments(m, state_of(m, cut_masks()), FragmentOptions{});
  EXPECT_EQ(f.tensile_cracks, 5);
  EXPECT_EQ(f.shear_cracks, 4);
  EXPECT_DOUBLE_EQ(f.tensile_shear_ratio, 1.25);
  // A ruptured non-interface bond of an interface cell is intra-granular tensile.
  std::vector<std::uint32_t> b(5, 0u);
  b[4] = bond(1);  // (1,3) of T3 lies in grain A
  const CrackCounts j = count_cracks(m, b);
  EXPECT_EQ(j.intra_tensile, 1);
  EXPECT_EQ(j.inter_tensile + j.inter_shear + j.intra_shear, 0);
  EXPECT_EQ(analyse_fragments(m, state_of(m, b), FragmentOptions{}).tensile_shear_ratio, 0.0);  // no shear crack
}

TEST(Fragments, FailureAreaIsExact) {
  const HostModel m = two_blocks();
  const FragmentStats f = analyse_fragments(m, state_of(m, cut_masks()), FragmentOptions{});
  // T0 (an angle only), Q0, T2, T3; T1 is intact.
  EXPECT_EQ(f.failure_area, 0.5e-6 + 1e-6 + 0.5e-6 + 0.5e-6);
  EXPECT_EQ(f.failure_area_fraction, (0.5e-6 + 1e-6 + 0.5e-6 + 0.5e-6) / (0.5e-6 + 0.5e-6 + 1e-6 + 0.5e-6 + 0.5e-6));
  const FragmentStats g = analyse_fragments(m, state_of(m, std::vector<std::uint32_t>(5, 0u)), FragmentOptions{});
  EXPECT_EQ(g.failure_area, 0.0);
  EXPECT_EQ(g.fragments, 1);
  EXPECT_EQ(g.detached, 0);
}

TEST(Fragments, MeshedModelIntactAndFullyBroken) {
  // A gmsh mesh through build_model: intact, one fragment; every bond ruptured, every node
  // alone, its label its own id.
  for (CellShape shape : {CellShape::triangle, CellShape::quad}) {
    const Mesh mesh = mesh_rectangle(0.010, 0.008, 0.002, shape);
    const HostModel m = gbdvib::testing::model_of(mesh, gbdvib::testing::material(0.2));
    EXPECT_EQ(fragment_labels(m, std::vector<std::uint32_t>(m.num_cells(), 0u)), std::vector<int>(m.num_nodes(), 0));
    std::vector<std::uint32_t> all;
    for (const CellBlockHost* b : m.blocks()) all.insert(all.end(), b->ncell, (1u << b->bonds_per_cell()) - 1u);
    std::vector<int> ids(m.num_nodes());
    for (std::size_t n = 0; n < ids.size(); ++n) ids[n] = int(n);
    EXPECT_EQ(fragment_labels(m, all), ids);
    StateSnapshot s = state_of(m, all);
    const FragmentStats f = analyse_fragments(m, s, FragmentOptions{});
    EXPECT_EQ(f.fragments, int(m.num_nodes()));
    EXPECT_NEAR(f.failure_area, 0.010 * 0.008, 1e-15);
    EXPECT_DOUBLE_EQ(f.failure_area_fraction, 1.0);
  }
}

TEST(Fragments, MismatchedStateThrows) {
  const HostModel m = two_blocks();
  EXPECT_THROW(fragment_labels(m, std::vector<std::uint32_t>(4, 0u)), std::invalid_argument);
  StateSnapshot s = state_of(m, cut_masks());
  s.vx.pop_back();
  EXPECT_THROW(analyse_fragments(m, s, FragmentOptions{}), std::invalid_argument);
}

}  // namespace
