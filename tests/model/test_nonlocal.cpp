// The nonlocal reading of the grain boundary's stress (kernels/nonlocal_stress.hpp): its
// neighbourhoods against a brute-force search, and, with ℓ below the centroid spacing (each cell
// its own only neighbour), the cell reading's bits through the engine: the same interface bonds
// fail under the same stretch, so the virial pass, the CSR and the block offsets agree with the
// cell's own stress.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kernels/engine.hpp"
#include "kernels/nonlocal_plan.hpp"
#include "tests/support/grain_test_case.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

namespace {

struct Centroids {
  std::vector<double> x, y, v;
};
Centroids interface_centroids(const HostModel& m) {
  Centroids c;
  for (const CellBlockArrays* b : {static_cast<const CellBlockArrays*>(&m.tri_if), static_cast<const CellBlockArrays*>(&m.quad_if)})
    for (std::size_t k = 0; k < b->ncell; ++k) {
      double x = 0, y = 0;
      for (int a = 0; a < b->N; ++a) {
        x += m.x[std::size_t(b->nodes[k * std::size_t(b->N) + std::size_t(a)])];
        y += m.y[std::size_t(b->nodes[k * std::size_t(b->N) + std::size_t(a)])];
      }
      c.x.push_back(x / b->N);
      c.y.push_back(y / b->N);
      c.v.push_back(b->volume[k]);
    }
  return c;
}

}  // namespace

TEST(NonlocalStress, NeighbourhoodsAreEveryInterfaceCellWithinTheLength) {
  const Built b = build_grains(small_case());
  const HostModel& m = b.gm.model;
  const Centroids c = interface_centroids(m);
  ASSERT_GT(c.x.size(), 100u) << "the small case must have interface cells";
  const double ell = 1.3e-3;
  const NonlocalPlan p = plan_nonlocal(m, ell);
  ASSERT_EQ(p.ptr.size(), c.x.size() + 1);
  for (std::size_t g = 0; g < c.x.size(); ++g) {
    std::vector<int> brute;
    double vsum = 0;
    for (std::size_t h = 0; h < c.x.size(); ++h)
      if (std::hypot(c.x[h] - c.x[g], c.y[h] - c.y[g]) <= ell) {
        brute.push_back(int(h));
        vsum += c.v[h];
      }
    const std::vector<int> got(p.idx.begin() + p.ptr[g], p.idx.begin() + p.ptr[g + 1]);
    ASSERT_EQ(got, brute) << "interface cell " << g;
    EXPECT_NEAR(p.scale[g], c.v[g] / vsum, 1e-15) << "interface cell " << g;
    EXPECT_EQ(p.volume[g], c.v[g]) << "interface cell " << g;  // the intact average's own Σ V
  }
  EXPECT_THROW(plan_nonlocal(m, 0.0), std::invalid_argument);
}

TEST(NonlocalStress, TheScreensBinsHoldEveryCellOnceAndSeeEveryNeighbour) {
  // kernels/nonlocal_screen.hpp bounds a cell's average by maxima over its bin's near bins: they
  // must hold every neighbour of every cell of the bin, and a bin only cells within ℓ/2 squares.
  const Built b = build_grains(small_case());
  const HostModel& m = b.gm.model;
  const Centroids c = interface_centroids(m);
  const double ell = 1.3e-3;
  const NonlocalPlan p = plan_nonlocal(m, ell);
  const std::size_t n = c.x.size(), nbin = p.bin_ptr.size() - 1;
  ASSERT_EQ(p.bin_of.size(), n);
  ASSERT_EQ(p.bin_cells.size(), n);
  ASSERT_EQ(p.near_ptr.size(), nbin + 1);
  EXPECT_GT(nbin, 20u);
  std::vector<int> seen(n, 0);
  for (std::size_t k = 0; k < nbin; ++k) {
    ASSERT_LT(p.bin_ptr[k], p.bin_ptr[k + 1]) << "bin " << k << " is empty";
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int q = p.bin_ptr[k]; q < p.bin_ptr[k + 1]; ++q) {
      const std::size_t g = std::size_t(p.bin_cells[std::size_t(q)]);
      ++seen[g];
      EXPECT_EQ(p.bin_of[g], int(k));
      x0 = std::min(x0, c.x[g]), x1 = std::max(x1, c.x[g]), y0 = std::min(y0, c.y[g]), y1 = std::max(y1, c.y[g]);
    }
    EXPECT_LE(x1 - x0, 0.5 * ell);
    EXPECT_LE(y1 - y0, 0.5 * ell);
    const std::vector<int> near(p.near_bins.begin() + p.near_ptr[k], p.near_bins.begin() + p.near_ptr[k + 1]);
    EXPECT_TRUE(std::is_sorted(near.begin(), near.end()) && std::adjacent_find(near.begin(), near.end()) == near.end());
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), (long)n) << "every cell in exactly one bin";
  int longest = 0;
  for (std::size_t g = 0; g < n; ++g) {
    const std::size_t k = std::size_t(p.bin_of[g]);
    const auto first = p.near_bins.begin() + p.near_ptr[k], last = p.near_bins.begin() + p.near_ptr[k + 1];
    longest = std::max(longest, p.ptr[g + 1] - p.ptr[g]);
    for (int q = p.ptr[g]; q < p.ptr[g + 1]; ++q)
      ASSERT_TRUE(std::binary_search(first, last, p.bin_of[std::size_t(p.idx[std::size_t(q)])]))
          << "cell " << g << "'s neighbour " << p.idx[std::size_t(q)] << " is in no near bin of its bin";
  }
  EXPECT_EQ(p.max_neighbours, longest);
}

TEST(NonlocalStress, ALengthBelowTheCellSpacingIsTheCellReading) {
  CaseSpec cs = small_case();
  cs.grain_boundary.contact_stress = ContactStress::cell;
  cs.grain_boundary.tensile_strength = 2e6;  // low: a 0.1 % stretch fails many interface bonds
  cs.grain_boundary.cohesion = 1e9;          // and none in shear
  const Built b = build_grains(cs);
  const HostModel& m = b.gm.model;
  std::vector<double> x = m.x, y = m.y;
  for (std::size_t n = 0; n < x.size(); ++n) {  // stretch along y, contraction along x
    y[n] *= 1.0 + 1e-3;
    x[n] *= 1.0 - 2e-4;
  }
  std::vector<std::uint32_t> masks[2];
  for (int k = 0; k < 2; ++k) {
    EngineOptions o;
    o.dt = 1e-9;
    o.contact = contact_law(cs.grain_boundary);
    if (k == 1) o.contact.nonlocal_length = 1e-7;  // below any centroid spacing: each cell alone
    auto e = make_engine(m, Constraints{}, o);
    e->set_state(at_rest(m, x, y));
    e->compute_forces();
    masks[k] = e->current_state(0, 0).rupture_mask;
  }
  const long long failed = std::count_if(masks[0].begin(), masks[0].end(), [](std::uint32_t v) { return v != 0; });
  EXPECT_GT(failed, 50) << "the stretch must fail interface bonds, or the comparison tests nothing";
  EXPECT_EQ(masks[0], masks[1]);
}

TEST(NonlocalStress, AveragingChangesWhichBondsFail) {
  // The same stretch with ℓ = 2 mm: the corners' concentrations averaged out, fewer cells fail
  // (a reading that silently fell back to the cell's own stress would give the same masks).
  CaseSpec cs = small_case();
  cs.grain_boundary.contact_stress = ContactStress::cell;
  cs.grain_boundary.tensile_strength = 2e6;
  cs.grain_boundary.cohesion = 1e9;
  const Built b = build_grains(cs);
  const HostModel& m = b.gm.model;
  std::vector<double> x = m.x, y = m.y;
  for (std::size_t n = 0; n < x.size(); ++n) {
    y[n] *= 1.0 + 1e-3;
    x[n] *= 1.0 - 2e-4;
  }
  long long failed[2];
  for (int k = 0; k < 2; ++k) {
    EngineOptions o;
    o.dt = 1e-9;
    o.contact = contact_law(cs.grain_boundary);
    if (k == 1) o.contact.nonlocal_length = 2e-3;
    auto e = make_engine(m, Constraints{}, o);
    e->set_state(at_rest(m, x, y));
    e->compute_forces();
    const auto masks = e->current_state(0, 0).rupture_mask;
    failed[k] = std::count_if(masks.begin(), masks.end(), [](std::uint32_t v) { return v != 0; });
  }
  EXPECT_NE(failed[0], failed[1]);
}

namespace {

// The small case with the cell reading at σ̄_n and c, and its nodes under a homogeneous strain
// (ε_xx, ε_yy).
struct Strained {
  Built b;
  std::vector<double> x, y;
  const HostModel& model() const { return b.gm.model; }
};
Strained strained(double exx, double eyy, double sigma_n, double c, ContactLaw& law) {
  CaseSpec cs = small_case();
  cs.grain_boundary.contact_stress = ContactStress::cell;
  cs.grain_boundary.tensile_strength = sigma_n;
  cs.grain_boundary.cohesion = c;
  law = contact_law(cs.grain_boundary);
  Strained s{build_grains(cs), {}, {}};
  s.x = s.model().x;
  s.y = s.model().y;
  for (std::size_t n = 0; n < s.x.size(); ++n) {
    s.x[n] *= 1.0 + exx;
    s.y[n] *= 1.0 + eyy;
  }
  return s;
}

// The rupture masks after one force pass from state st with the contact law `law`.
std::vector<std::uint32_t> one_pass(const Strained& s, const ContactLaw& law, const StateSnapshot& st) {
  EngineOptions o;
  o.dt = 1e-9;
  o.contact = law;
  auto e = make_engine(s.model(), Constraints{}, o);
  e->set_state(st);
  e->compute_forces();
  return e->current_state(0, 0).rupture_mask;
}

// The interface cells' rupture masks after one force pass under a homogeneous strain of the small
// case's nodes (ε_xx, ε_yy), with the cell reading at ℓ (0: the cell's own) and its criteria.
std::vector<std::uint32_t> masks_under(double exx, double eyy, double sigma_n, double c, double ell, bool tensile_only) {
  ContactLaw law;
  const Strained s = strained(exx, eyy, sigma_n, c, law);
  law.nonlocal_length = ell;
  law.nonlocal_tensile_only = tensile_only;
  return one_pass(s, law, at_rest(s.model(), s.x, s.y));
}

// After one force pass under the stretch of TensileCriteria… (σ̄_n 2 MPa, no shear failure, ℓ 2 mm),
// the cells' masks when every `every`-th interface cell starts with its first bond ruptured (0:
// none), averaged over all neighbours or over the intact ones; `cracked` marks those cells.
struct CrackedMasks {
  std::vector<std::uint32_t> masks;
  std::vector<char> cracked;
  // the cells that fail in this pass, the pre-cracked ones left out
  long long fresh() const {
    long long n = 0;
    for (std::size_t c = 0; c < masks.size(); ++c) n += !cracked[c] && masks[c] != 0u;
    return n;
  }
};
CrackedMasks masks_with_cracks(int every, bool intact) {
  ContactLaw law;
  const Strained s = strained(-2e-4, 1e-3, 2e6, 1e9, law);
  law.nonlocal_length = 2e-3;
  law.nonlocal_tensile_only = true;
  law.nonlocal_intact = intact;
  StateSnapshot st = at_rest(s.model(), s.x, s.y);
  CrackedMasks r;
  r.cracked.assign(st.rupture_mask.size(), 0);
  const std::size_t first_if = s.model().tri.ncell + s.model().quad.ncell;
  if (every > 0)
    for (std::size_t c = first_if; c < st.rupture_mask.size(); c += std::size_t(every)) {
      st.rupture_mask[c] = rupture_mask::bond_bit(0);
      r.cracked[c] = 1;
    }
  r.masks = one_pass(s, law, st);
  return r;
}

long long count_failed(const std::vector<std::uint32_t>& v) {
  return std::count_if(v.begin(), v.end(), [](std::uint32_t m) { return m != 0; });
}

}  // namespace

TEST(NonlocalStress, TensileCriteriaAverageTensionLikeBoth) {
  // No shear failure possible (c 1 GPa): "tensile" and "both" read the same average for the
  // tensile criterion, so the same bonds fail; and not those of the cell's own stress.
  const auto both = masks_under(-2e-4, 1e-3, 2e6, 1e9, 2e-3, false);
  const auto tensile = masks_under(-2e-4, 1e-3, 2e6, 1e9, 2e-3, true);
  const auto own = masks_under(-2e-4, 1e-3, 2e6, 1e9, 0.0, false);
  EXPECT_GT(count_failed(both), 20) << "the stretch must fail interface bonds, or the comparison tests nothing";
  EXPECT_EQ(tensile, both);
  EXPECT_NE(tensile, own);
}

TEST(NonlocalStress, TensileCriteriaKeepTheCellsOwnStressForShear) {
  // Axial compression with σ̄_n out of reach (1 GPa): only shear fails bonds, and "tensile" reads
  // it from the cell's own stress, as the local cell reading does; "both" averages it too.
  const auto tensile = masks_under(2e-4, -1.5e-3, 1e9, 10e6, 2e-3, true);
  const auto own = masks_under(2e-4, -1.5e-3, 1e9, 10e6, 0.0, false);
  const auto both = masks_under(2e-4, -1.5e-3, 1e9, 10e6, 2e-3, false);
  EXPECT_GT(count_failed(own), 20) << "the compression must fail interface bonds in shear, or the comparison tests nothing";
  EXPECT_EQ(tensile, own);
  EXPECT_NE(tensile, both);
}

TEST(NonlocalStress, IntactAverageIsTheAverageOverAllBeforeAnyRupture) {
  // No cell has a ruptured bond yet: the intact reading leaves nothing out (the same bits).
  const auto all = masks_with_cracks(0, false), intact = masks_with_cracks(0, true);
  EXPECT_GT(all.fresh(), 20) << "the stretch must fail interface bonds, or the comparison tests nothing";
  EXPECT_EQ(intact.masks, all.masks);
}

TEST(NonlocalStress, IntactAverageLeavesTheCrackedCellsOutOfTheirNeighboursAverage) {
  // Every third interface cell starts cracked: its open bond carries nothing, so its stress is
  // relieved and, averaged in, it lowers its neighbours' σ_n: fewer cells fail than without the
  // cracks. Left out, the neighbours read the intact material's stress: more of them fail.
  const auto none = masks_with_cracks(0, false);
  const auto all = masks_with_cracks(3, false), intact = masks_with_cracks(3, true);
  EXPECT_LT(all.fresh(), none.fresh());
  EXPECT_GT(intact.fresh(), all.fresh());
}
