// The account of what flies (host/analysis/fragment_energy.hpp) on a hand-cut specimen: a block cut free
// at the free face and moving out, its kinetic energy by hand, its reach counted cell by cell
// apart from the code, the ratio, the flag, the csv, and bad accounts refused.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "host/analysis/fragment_energy.hpp"
#include "common/cell_layout.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;

namespace {

// A 20 × 10 mm triangle specimen at 2 mm; the block of nodes x > 14 mm cut free (every bond
// that crosses x = 14 mm ruptured), moving at `v` out of the face x = 20 mm.
struct CutBlock {
  HostModel m = gbdvib::testing::model_of(mesh_rectangle(0.020, 0.010, 0.002, CellShape::triangle),
                                          gbdvib::testing::material(0.2));
  std::vector<char> in;
  StateSnapshot st;
  CutBlock(double v) {
    in.assign(m.num_nodes(), 0);
    for (std::size_t n = 0; n < m.num_nodes(); ++n) in[n] = m.x[n] > 0.014 + 1e-9;
    st = gbdvib::testing::at_rest(m, m.x, m.y);
    std::size_t cell = 0;
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c, ++cell)
        for (int k = 0; k < CellTopology<3>::NB; ++k)
          if (in[b->nodes[c * 3 + CellTopology<3>::bi(k)]] != in[b->nodes[c * 3 + CellTopology<3>::bj(k)]])
            st.rupture_mask[cell] |= 1u << k;
    for (std::size_t n = 0; n < m.num_nodes(); ++n)
      if (in[n]) st.vx[n] = v;
  }
  // Cells with a node in the block, counted here by their own loop.
  int reach_cells() const {
    int k = 0;
    for (const CellBlockHost* b : m.blocks())
      for (std::size_t c = 0; c < b->ncell; ++c)
        k += in[b->nodes[c * 3]] || in[b->nodes[c * 3 + 1]] || in[b->nodes[c * 3 + 2]];
    return k;
  }
  double kinetic(double v) const {
    double k = 0;
    for (std::size_t n = 0; n < m.num_nodes(); ++n)
      if (in[n]) k += 0.5 * m.mass[n] * v * v;
    return k;
  }
};

CellAccounts uniform(const HostModel& m, double strain, double rupture, double friction) {
  return {std::vector<double>(m.num_cells(), strain), std::vector<double>(m.num_cells(), rupture),
          std::vector<double>(m.num_cells(), friction), {}};
}

}  // namespace

TEST(FlyingEnergy, CutBlockAgainstItsReachByHand) {
  const double v = 12.0;
  const CutBlock k(v);
  const Components comp = find_components(k.m, k.st);
  FragmentOptions o;  // normal +x, threshold 1 m/s
  // 2 mJ per m in every cell at the release; since then 0.5 mJ of rupture, 0.1 of friction
  const FlyingEnergy e = flying_energy(k.m, k.st, comp, o, uniform(k.m, 2e-3, 1e-3, 0.0),
                                       uniform(k.m, 0.7e-3, 1.5e-3, 0.1e-3));
  ASSERT_EQ(e.pieces.size(), 1u);
  const PieceEnergy& p = e.pieces[0];
  EXPECT_FALSE(p.debris);
  EXPECT_NEAR(p.speed, v, 1e-12);
  EXPECT_NEAR(p.max_node_speed, v, 1e-12);
  EXPECT_NEAR(p.kinetic, k.kinetic(v), 1e-12 * k.kinetic(v));
  const int cells = k.reach_cells();
  ASSERT_GT(cells, 0);
  EXPECT_NEAR(p.reach_at_release, 2e-3 * cells, 1e-15);
  EXPECT_NEAR(p.reach_now, 0.7e-3 * cells, 1e-15);
  EXPECT_NEAR(p.rupture, 0.5e-3 * cells, 1e-15);
  EXPECT_NEAR(p.friction, 0.1e-3 * cells, 1e-15);
  EXPECT_NEAR(p.ratio, k.kinetic(v) / (2e-3 * cells), 1e-12);
  EXPECT_EQ(e.unexplained, p.ratio > 1 ? 1 : 0);
  // The same block with less energy within its reach than it carries: flagged.
  const double little = 0.5 * k.kinetic(v) / cells;
  const FlyingEnergy f = flying_energy(k.m, k.st, comp, o, uniform(k.m, little, 0, 0), uniform(k.m, 0, 0, 0));
  EXPECT_EQ(f.unexplained, 1);
  EXPECT_EQ(f.unexplained_fragments, 1);  // four nodes and more with intact cells: a fragment
  EXPECT_NEAR(f.max_ratio, 2.0, 1e-12);
  // The same, with the reach's cells holding 3× `little` at a sample after the release (the
  // loading went on): explained by what they stored since, ratio 2/3; a peak kept below the
  // release's strain does not lower the reference.
  CellAccounts later = uniform(k.m, 0, 0, 0);
  later.peak_strain.assign(k.m.num_cells(), 3 * little);
  const FlyingEnergy g = flying_energy(k.m, k.st, comp, o, uniform(k.m, little, 0, 0), later);
  EXPECT_EQ(g.unexplained, 0);
  EXPECT_NEAR(g.pieces[0].reach_at_release, little * cells, 1e-15);
  EXPECT_NEAR(g.pieces[0].reach_peak, 3 * little * cells, 1e-12 * little * cells);
  EXPECT_NEAR(g.max_ratio, 2.0 / 3.0, 1e-12);
  later.peak_strain.assign(k.m.num_cells(), 0.1 * little);
  EXPECT_NEAR(flying_energy(k.m, k.st, comp, o, uniform(k.m, little, 0, 0), later).max_ratio, 2.0, 1e-12);
  later.peak_strain.pop_back();
  EXPECT_THROW(flying_energy(k.m, k.st, comp, o, uniform(k.m, little, 0, 0), later), std::invalid_argument);
  // Without a peak the reference is the release's.
  EXPECT_NEAR(f.pieces[0].reach_peak, f.pieces[0].reach_at_release, 0.0);
  // Moving into the specimen or slower than the threshold: not in the account.
  for (double w : {-v, 0.5}) {
    const CutBlock q(w);
    EXPECT_TRUE(flying_energy(q.m, q.st, find_components(q.m, q.st), o, uniform(q.m, 1, 0, 0), uniform(q.m, 1, 0, 0))
                    .pieces.empty())
        << "v " << w;
  }
}

TEST(FlyingEnergy, CsvHasARowPerPieceWithUnits) {
  const CutBlock k(12.0);
  const FlyingEnergy e = flying_energy(k.m, k.st, find_components(k.m, k.st), FragmentOptions{},
                                       uniform(k.m, 2e-3, 0, 0), uniform(k.m, 1e-3, 0, 0));
  const std::string path = ::testing::TempDir() + "gbdvib_fragments.csv";
  write_flying_energy_csv(path, e);
  std::ifstream f(path);
  std::string header, row, extra;
  std::getline(f, header);
  std::getline(f, row);
  EXPECT_FALSE(std::getline(f, extra));
  EXPECT_NE(header.find("kinetic_J_per_m"), std::string::npos);
  EXPECT_NE(header.find("speed_m_s"), std::string::npos);
  std::stringstream ss(row);
  std::string label;
  std::getline(ss, label, ',');
  EXPECT_EQ(std::stoi(label), e.pieces[0].label);
}

TEST(FlyingEnergy, RaiseToKeepsTheLargestPerCell) {
  std::vector<double> peak{1.0, 5.0, 2.0};
  raise_to(peak, {3.0, 4.0, 2.0});
  EXPECT_EQ(peak, (std::vector<double>{3.0, 5.0, 2.0}));
  EXPECT_THROW(raise_to(peak, {1.0}), std::invalid_argument);
}

TEST(FlyingEnergy, AccountsOfAnotherModelThrow) {
  const CutBlock k(12.0);
  const Components comp = find_components(k.m, k.st);
  CellAccounts bad = uniform(k.m, 1, 0, 0);
  bad.friction.pop_back();
  EXPECT_THROW(flying_energy(k.m, k.st, comp, FragmentOptions{}, bad, uniform(k.m, 1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(flying_energy(k.m, k.st, comp, FragmentOptions{}, uniform(k.m, 1, 0, 0), bad), std::invalid_argument);
}
