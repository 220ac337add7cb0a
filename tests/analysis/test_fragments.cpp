// Fragments over intact bonds on hand-made models: exact labels, the main body, an ejected
// fragment's speed and kinetic energy by hand, crack classes from hand-set masks, failure area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "host/analysis/fragments.hpp"
#include "common/cell_layout.hpp"
#include "tests/support/test_util.hpp"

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
std::uint32_t shear(int b) { return 1u << (rupture_mask::shear_bit0 + b); }

// The cut that detaches grain A from grain B (two tensile, two shear failures on the
// boundary), isolates node 7 (quad bonds of its local node 2: (0,2), (1,2), (2,3)), and
// ruptures one angle in T0 and one in Q0 (which cut nothing).
std::vector<std::uint32_t> cut_masks() {
  return {angle(3, 0), 0u, bond(1) | bond(3) | bond(5) | angle(4, 4),
          bond(0) | bond(1) | shear(1), bond(0) | bond(2) | shear(2)};
}

StateSnapshot state_of(const HostModel& m, std::vector<std::uint32_t> broken) {
  StateSnapshot s = gbdvib::testing::at_rest(m, m.x, m.y);
  s.rupture_mask = std::move(broken);
  return s;
}

void expect_rel(double got, double want) { EXPECT_NEAR(got, want, 1e-12 * std::abs(want)) << "want " << want; }

void expect_flying(const FragmentStats& f, int nodes, double mass, double ke) {
  EXPECT_EQ(f.flying_nodes, nodes);
  expect_rel(f.flying_mass, mass);
  expect_rel(f.flying_kinetic_energy, ke);
}

void expect_no_crater(const FragmentStats& f) {
  EXPECT_EQ(f.crater_area, 0.0);
  EXPECT_EQ(f.crater_depth, 0.0);
}

void expect_nothing_ejected(const FragmentStats& f) {
  EXPECT_EQ(f.ejected, 0);
  EXPECT_EQ(f.ejected_mass, 0.0);
  EXPECT_EQ(f.ejected_kinetic_energy, 0.0);
  EXPECT_EQ(f.max_ejection_speed, 0.0);
  EXPECT_EQ(f.largest_ejected_mass, 0.0);
}

// `count` debris of `nodes` nodes, mass and kinetic energy in all.
void expect_debris(const FragmentStats& f, int count, int nodes, double mass, double ke) {
  EXPECT_EQ(f.debris, count);
  EXPECT_EQ(f.debris_nodes, nodes);
  expect_rel(f.debris_mass, mass);
  expect_rel(f.debris_kinetic_energy, ke);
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
  EXPECT_EQ(f.components, 3);
  EXPECT_EQ(f.fragments, 2);  // the main body and grain A; node 7 alone is debris
  EXPECT_EQ(f.main_body_nodes, 3);  // grain B without node 7: masses 5 + 6 + 7
  EXPECT_DOUBLE_EQ(f.main_body_mass, 18.0);
  EXPECT_EQ(f.detached, 1);
  expect_debris(f, 1, 1, 8.0, 0.5 * 8.0 * 4.0);
  EXPECT_EQ(f.ejected, 1);
  EXPECT_DOUBLE_EQ(f.ejected_mass, 10.0);
  const double v_com = (1 * 1.0 + 2 * 2.0 + 3 * 4.0 + 4 * 5.0) / 10.0;  // 3.7 m/s
  EXPECT_DOUBLE_EQ(f.max_ejection_speed, v_com);
  EXPECT_DOUBLE_EQ(f.mean_ejection_speed, v_com);
  const double ke = 0.5 * (1 * 1.0 + 2 * 4.0 + 3 * 16.0 + 4 * 25.0) + 0.5 * 10.0 * 0.25;  // 79.75 J per m
  EXPECT_DOUBLE_EQ(f.ejected_kinetic_energy, ke);

  // Out of the face x−: node 7 alone (2 m/s) is debris, not an ejected fragment; grain A
  // moves the other way.
  o.normal_x = -3.0;  // not unit: normalised
  const FragmentStats g = analyse_fragments(m, s, o);
  expect_nothing_ejected(g);
  expect_debris(g, 1, 1, 8.0, 0.5 * 8.0 * 4.0);
  EXPECT_EQ(g.ejected_debris, 1);
  EXPECT_DOUBLE_EQ(g.ejected_debris_mass, 8.0);
  EXPECT_DOUBLE_EQ(g.mean_speed_debris, 2.0);
  // Kept as a fragment when one node is enough.
  o.min_fragment_nodes = 1;
  const FragmentStats g1 = analyse_fragments(m, s, o);
  EXPECT_EQ(g1.ejected, 0);  // node 7 holds no intact cell: still debris
  EXPECT_EQ(g1.debris, 1);
  o.min_fragment_nodes = 4;

  // Below the threshold nothing is ejected, but the detached fragments still count.
  o.normal_x = 1.0;
  o.speed_threshold = 4.0;
  const FragmentStats h = analyse_fragments(m, s, o);
  EXPECT_EQ(h.ejected, 0);
  EXPECT_EQ(h.detached, 1);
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
  EXPECT_EQ(g.components, 1);
  EXPECT_EQ(g.detached, 0);
  EXPECT_EQ(g.debris, 0);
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
    EXPECT_EQ(f.components, int(m.num_nodes()));
    EXPECT_EQ(f.fragments, 1);  // the main body (one node); every other node is debris
    EXPECT_EQ(f.debris, int(m.num_nodes()) - 1);
    EXPECT_NEAR(f.failure_area, 0.010 * 0.008, 1e-15);
    EXPECT_DOUBLE_EQ(f.failure_area_fraction, 1.0);
  }
}

// Masks of a triangle model with the bonds (i, j) for which rupture(i, j) holds ruptured,
// asked in block, cell, local bond order.
template <class F>
std::vector<std::uint32_t> rupture_where(const HostModel& m, F&& rupture) {
  std::vector<std::uint32_t> broken;
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const int* nd = &b->nodes[c * b->N];
      std::uint32_t mask = 0;
      for (int k = 0; k < CellTopology<3>::NB; ++k)
        if (rupture(nd[CellTopology<3>::bi(k)], nd[CellTopology<3>::bj(k)])) mask |= 1u << k;
      broken.push_back(mask);
    }
  return broken;
}

// A 30 × 60 mm triangle mesh of the paper's SFUT shape (free face x = T = 30 mm) and a V-shaped
// wedge at the free face: the nodes with x > T − 12 mm · (1 − |y − 30 mm| / 15 mm), a wedge
// 12 mm deep and 30 mm high.
struct WedgeCase {
  HostModel m;
  std::vector<char> in;  // per node: in the wedge
  double mass = 0;       // the wedge's mass (kg per m)
  int nodes = 0;
  WedgeCase() : m(gbdvib::testing::model_of(mesh_rectangle(0.030, 0.060, 0.002, CellShape::triangle),
                                            gbdvib::testing::material(0.2))) {
    in.assign(m.num_nodes(), 0);
    for (std::size_t n = 0; n < m.num_nodes(); ++n) {
      in[n] = m.x[n] > 0.030 - 0.012 * (1.0 - std::abs(m.y[n] - 0.030) / 0.015) + 1e-9;
      if (in[n]) {
        mass += m.mass[n];
        ++nodes;
      }
    }
  }
  // Masks with every bond across the wedge's boundary ruptured but the first `keep` of them.
  std::vector<std::uint32_t> cut(int keep = 0) const {
    return rupture_where(m, [&](int i, int j) { return in[i] != in[j] && keep-- <= 0; });
  }
  // The state with the wedge at v_x = v (the rest at rest).
  StateSnapshot moving(std::vector<std::uint32_t> broken, double v) const {
    StateSnapshot s = state_of(m, std::move(broken));
    for (std::size_t n = 0; n < m.num_nodes(); ++n)
      if (in[n]) s.vx[n] = v;
    return s;
  }
};

TEST(Fragments, WedgeCutFreeReadsItsMassSpeedAndEnergy) {
  const WedgeCase w;
  ASSERT_EQ(w.m.quad.ncell + w.m.quad_if.ncell, 0u);
  ASSERT_GT(w.nodes, 20);
  const FragmentStats f = analyse_fragments(w.m, w.moving(w.cut(), 5.0), FragmentOptions{});
  EXPECT_EQ(f.components, 2);
  EXPECT_EQ(f.fragments, 2);
  EXPECT_EQ(f.debris, 0);
  EXPECT_EQ(f.detached, 1);
  EXPECT_EQ(f.ejected, 1);
  expect_rel(f.ejected_mass, w.mass);
  expect_rel(f.max_ejection_speed, 5.0);
  expect_rel(f.mean_ejection_speed, 5.0);
  expect_rel(f.ejected_kinetic_energy, 0.5 * w.mass * 25.0);
  expect_flying(f, w.nodes, w.mass, 0.5 * w.mass * 25.0);
  EXPECT_EQ(f.largest_ejected_nodes, w.nodes);
  expect_rel(f.largest_ejected_mass, w.mass);
  expect_rel(f.largest_ejected_speed, 5.0);
  expect_rel(f.largest_ejected_area, w.mass / 2600.0);  // one material: area = mass / ρ
  // One grain: the wedge is small against it; the size class follows grain_area.
  expect_rel(f.grain_area, 0.030 * 0.060);
  EXPECT_EQ(f.ejected_small, 1);
  EXPECT_EQ(f.ejected_large, 0);
  expect_rel(f.mean_speed_small, 5.0);
  EXPECT_EQ(f.mean_speed_large, 0.0);
  FragmentOptions o;
  o.grain_area = 1e-6;  // 1 mm² grains: the wedge is large
  const FragmentStats g = analyse_fragments(w.m, w.moving(w.cut(), 5.0), o);
  EXPECT_EQ(g.ejected_small, 0);
  EXPECT_EQ(g.ejected_large, 1);
  expect_rel(g.mean_speed_large, 5.0);
  expect_no_crater(f);  // nothing has moved yet
}

TEST(Fragments, WedgeStillBondedFliesButIsNotEjected) {
  const WedgeCase w;
  const FragmentStats f = analyse_fragments(w.m, w.moving(w.cut(1), 5.0), FragmentOptions{});
  EXPECT_EQ(f.components, 1);
  expect_nothing_ejected(f);
  expect_flying(f, w.nodes, w.mass, 0.5 * w.mass * 25.0);
}

TEST(Fragments, SingleDetachedNodeIsDebrisThatFlies) {
  const WedgeCase w;
  // The free-face node nearest mid-height, every bond of it ruptured, at v_x 50 m/s.
  int node = -1;
  for (std::size_t n = 0; n < w.m.num_nodes(); ++n)
    if (w.m.x[n] > 0.030 - 1e-9 && (node < 0 || std::abs(w.m.y[n] - 0.030) < std::abs(w.m.y[node] - 0.030)))
      node = int(n);
  ASSERT_GE(node, 0);
  StateSnapshot s = state_of(w.m, rupture_where(w.m, [&](int i, int j) { return i == node || j == node; }));
  s.vx[node] = 50.0;
  const double mn = w.m.mass[node], ke = 0.5 * mn * 2500.0;
  const FragmentStats f = analyse_fragments(w.m, s, FragmentOptions{});
  EXPECT_EQ(f.components, 2);
  EXPECT_EQ(f.fragments, 1);
  EXPECT_EQ(f.detached, 0);
  expect_nothing_ejected(f);
  expect_debris(f, 1, 1, mn, ke);
  EXPECT_EQ(f.ejected_debris, 1);
  expect_rel(f.ejected_debris_mass, mn);
  expect_rel(f.mean_speed_debris, 50.0);
  expect_flying(f, 1, mn, ke);
}

TEST(Fragments, CraterOfABlockMovedPastTheFace) {
  // Grain B of the hand-made blocks (x 2–3 mm, face x = 3 mm) moved by +2 mm: its quad, 1 mm²,
  // is past the face; its deepest nodes (4, 5) started at x = 2 mm: depth 1 mm.
  const HostModel m = two_blocks();
  StateSnapshot s = state_of(m, cut_masks());
  for (int n : {4, 5, 6, 7}) s.x[n] += 2e-3;
  const FragmentStats f = analyse_fragments(m, s, FragmentOptions{});
  expect_rel(f.crater_area, 1e-6);
  expect_rel(f.crater_depth, 1e-3);
  // Its shape: nodes 4-7 span y 0-1 mm, so a 1 x 1 mm rectangle filled whole; its deepest nodes
  // (4, 5 at depth 1 mm; 6, 7 at 0 lie beyond one mean cell size, 0.77 mm) sit at y 0 and 1 mm.
  expect_rel(f.crater_height, 1e-3);
  expect_rel(f.crater_cell_depth, 1e-3);
  expect_rel(f.crater_fill, 1.0);
  expect_rel(f.crater_apex_fraction, 0.5);
  // Within the tolerance (half the mean cell size, √(3 mm² / 5) / 2 ≈ 0.39 mm) nothing is past.
  StateSnapshot t = state_of(m, cut_masks());
  for (int n : {4, 5, 6, 7}) t.x[n] += 0.3e-3;
  expect_no_crater(analyse_fragments(m, t, FragmentOptions{}));
  // Only node 7 past the face: a depth (0, it started on the face) but no whole cell.
  StateSnapshot u = state_of(m, cut_masks());
  u.x[7] += 2e-3;
  expect_no_crater(analyse_fragments(m, u, FragmentOptions{}));
  // The whole specimen moved 5 mm past its face (x 0–3 mm): every cell, depth 3 mm.
  StateSnapshot v = state_of(m, cut_masks());
  for (double& x : v.x) x += 5e-3;
  const FragmentStats k = analyse_fragments(m, v, FragmentOptions{});
  expect_rel(k.crater_area, 3e-6);
  expect_rel(k.crater_depth, 3e-3);
}

// The crater of a region of the SFUT-shaped mesh moved 20 mm out of the face (past it by far more
// than the tolerance), the region given by the nodes for which inside(x, y) holds (mm).
template <class F>
FragmentStats crater_of(const WedgeCase& w, F&& inside) {
  StateSnapshot s = state_of(w.m, std::vector<std::uint32_t>(w.m.num_cells(), 0u));
  for (std::size_t n = 0; n < w.m.num_nodes(); ++n)
    if (inside(w.m.x[n] * 1e3, w.m.y[n] * 1e3)) s.x[n] += 0.020;
  return analyse_fragments(w.m, s, FragmentOptions{});
}

TEST(Fragments, CraterShapeTellsAVFromAOneSidedWedgeAndASlab) {
  // On the 2 mm mesh a region's cells follow its outline to within a cell: the tolerances are
  // a cell (2 mm) on the 30 mm height and the ratios' share of it. T = 30 mm is the face.
  const WedgeCase w;
  // The V: 12 mm deep at y = 30 mm, to nothing at y = 15 and 45 mm (area 1/2 · 12 · 30 mm²).
  const FragmentStats v = crater_of(w, [](double x, double y) { return x > 30.0 - 12.0 * (1.0 - std::abs(y - 30.0) / 15.0) + 1e-6; });
  EXPECT_NEAR(v.crater_height, 0.030, 0.004);
  EXPECT_NEAR(v.crater_depth, 0.012, 0.002);
  EXPECT_NEAR(v.crater_cell_depth, 0.012, 0.002);
  EXPECT_NEAR(v.crater_area, 0.5 * 0.012 * 0.030, 0.3 * 0.5 * 0.012 * 0.030);
  EXPECT_NEAR(v.crater_fill, 0.5, 0.1);
  EXPECT_NEAR(v.crater_apex_fraction, 0.5, 0.07);
  // A wedge cut by one inclined crack: 12 mm deep at its top (y = 45 mm), nothing at y = 15 mm.
  const FragmentStats one = crater_of(w, [](double x, double y) {
    return y > 15.0 - 1e-6 && y < 45.0 + 1e-6 && x > 30.0 - 12.0 * (y - 15.0) / 30.0 + 1e-6;
  });
  EXPECT_NEAR(one.crater_fill, 0.5, 0.1);
  EXPECT_GT(one.crater_apex_fraction, 0.85);
  // Mirrored (deepest at its bottom): the apex moves to the other end.
  const FragmentStats down = crater_of(w, [](double x, double y) {
    return y > 15.0 - 1e-6 && y < 45.0 + 1e-6 && x > 30.0 - 12.0 * (45.0 - y) / 30.0 + 1e-6;
  });
  EXPECT_LT(down.crater_apex_fraction, 0.15);
  // A slab 10 mm deep over y 15-45 mm: full, its deepest nodes all along it. Its cells' outline
  // is ragged by up to a cell on three sides while the extents are its extreme nodes', so its
  // fill reads low by up to about h (1/10 + 2/30) = 0.17 (0.88 on this mesh): far above the V's.
  const FragmentStats slab = crater_of(w, [](double x, double y) { return y > 15.0 - 1e-6 && y < 45.0 + 1e-6 && x > 20.0 - 1e-6; });
  EXPECT_GT(slab.crater_fill, 0.83);
  EXPECT_LE(slab.crater_fill, 1.0);
  EXPECT_NEAR(slab.crater_apex_fraction, 0.5, 0.07);
  // Nothing moved: no crater, no shape.
  const FragmentStats none = crater_of(w, [](double, double) { return false; });
  EXPECT_EQ(none.crater_height, 0.0);
  EXPECT_EQ(none.crater_cell_depth, 0.0);
  EXPECT_EQ(none.crater_fill, 0.0);
  EXPECT_EQ(none.crater_apex_fraction, 0.0);
}

TEST(Fragments, MismatchedStateThrows) {
  const HostModel m = two_blocks();
  EXPECT_THROW(fragment_labels(m, std::vector<std::uint32_t>(4, 0u)), std::invalid_argument);
  StateSnapshot s = state_of(m, cut_masks());
  s.vx.pop_back();
  EXPECT_THROW(analyse_fragments(m, s, FragmentOptions{}), std::invalid_argument);
  StateSnapshot t = state_of(m, cut_masks());
  t.x.pop_back();
  EXPECT_THROW(analyse_fragments(m, t, FragmentOptions{}), std::invalid_argument);
}

}  // namespace
