// The screen of the nonlocal tensile criterion (kernels/nonlocal_screen.hpp) on the backend under
// test: five interface cells in two bins, a refresh at t₀ and a step at t₁ with random stresses,
// against the average's traction written out here in double. The screen must never clear a bond
// whose traction at t₁ reaches the strength (what a bound that missed the rise since t₀, its own
// rounding or a neighbour's bin would do), must clear every bond when the strength lies above the
// largest possible rise (or it saves nothing), and must clear no bond in the bins near a newly
// cracked cell (the intact reading's weights have changed).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "kernels/device_transfer.hpp"
#include "kernels/nonlocal_screen.hpp"
#include "kernels/nonlocal_stress.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

// One refresh at t₀ (virials s0, no crack), one step at t₁ (virials s1, cracked flags), then for
// every cell g and normal m the screen's verdict at the strength sigma_t(g, m): out[3 (g M + m)] =
// cleared, out[… + 1] = the cell's bin's mode, out[… + 2] = the average's normal traction at t₁.
struct ScreenTrial {
  NonlocalStress<double> nl;
  View1<double> s0, s1, nx, ny, sigma_t;  // s0, s1: 3 per cell (xx, xy, yy)
  View1<int> cracked;
  int ncell, nbin, nnormal;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    const NonlocalScreen<double>& sc = nl.screen;
    for (int pass = 0; pass < 2; ++pass) {
      const View1<double>& s = pass == 0 ? s0 : s1;
      const bool refresh = pass == 0;
      for (int g = 0; g < ncell; ++g) {
        nl.sxx(g) = s(3 * g);
        nl.sxy(g) = s(3 * g + 1);
        nl.syy(g) = s(3 * g + 2);
        sc.record(g, nl.sxx(g), nl.sxy(g), nl.syy(g), refresh ? 0 : cracked(g), refresh);
      }
      for (int k = 0; k < nbin; ++k) sc.gather_bin(k);
      for (int k = 0; k < nbin; ++k) sc.gather_near(k, refresh);
      for (int g = 0; refresh && g < ncell; ++g) {
        double a, b, c;
        nl.averaged(g, a, b, c);
        sc.keep(g, a, b, c);
      }
    }
    for (int g = 0; g < ncell; ++g) {
      double Axx, Axy, Ayy;
      nl.averaged(g, Axx, Axy, Ayy);
      const double r = 1.0 / km::sqrt(nl.volume(g));
      for (int m = 0; m < nnormal; ++m) {
        const int o = 3 * (g * nnormal + m);
        const double a = nx(m) * r, b = ny(m) * r;
        out[o] = sc.clears(g, a, b, sigma_t(g * nnormal + m)) ? 1.0 : 0.0;
        out[o + 1] = sc.mode_of(g);
        out[o + 2] = cell_normal_traction(Axx, Axy, Ayy, a, b);
      }
    }
  }
};

struct ScreenScene {
  // The five cells of test_nonlocal_average.hpp: 0 and 1 see 0–3; 2 itself; 3 everyone; 4 sees 1, 3, 4.
  std::vector<int> ptr{0, 4, 8, 9, 14, 17};
  std::vector<int> idx{0, 1, 2, 3, 0, 1, 2, 3, 2, 0, 1, 2, 3, 4, 1, 3, 4};
  std::vector<double> volume{1.0, 2.5, 0.75, 1.5, 3.0};
  // Bins {0, 1, 2} and {3, 4}; bin 0's cells see bins 0 and 1, and so do bin 1's.
  std::vector<int> bin_of{0, 0, 0, 1, 1}, bin_ptr{0, 3, 5}, bin_cells{0, 1, 2, 3, 4}, near_ptr{0, 2, 4},
      near_bins{0, 1, 0, 1};
  std::vector<double> nx, ny;
  ScreenScene() {
    for (int m = 0; m < 8; ++m) {
      nx.push_back(std::cos(0.4 * m + 0.1));
      ny.push_back(std::sin(0.4 * m + 0.1));
    }
  }
  int ncell() const { return int(volume.size()); }
  int nnormal() const { return int(nx.size()); }

  NonlocalStress<double> on_backend() const {
    using device_transfer::upload;
    NonlocalStress<double> nl;
    const std::size_t n = volume.size(), nbin = bin_ptr.size() - 1;
    nl.volume = upload<double>("volume", volume);
    for (View1<double>* v : {&nl.sxx, &nl.sxy, &nl.syy}) *v = View1<double>("virial", n);
    std::vector<double> scale;
    for (std::size_t g = 0; g < n; ++g) scale.push_back(volume[g] / neighbour_volume(int(g)));
    nl.scale = upload<double>("scale", scale);
    NonlocalScreen<double>& sc = nl.screen;
    sc.on = true;
    sc.margin = 16.0 * (5 + 16) * std::numeric_limits<double>::epsilon();
    const std::pair<View1<int>*, const std::vector<int>*> lists[] = {
        {&nl.ptr, &ptr}, {&nl.idx, &idx}, {&sc.bin_of, &bin_of}, {&sc.bin_ptr, &bin_ptr},
        {&sc.bin_cells, &bin_cells}, {&sc.near_ptr, &near_ptr}, {&sc.near_bins, &near_bins}};
    for (const auto& [view, list] : lists) *view = upload<int>("list", *list);
    std::vector<double> inv_v;
    for (double v : volume) inv_v.push_back(1.0 / v);
    sc.inv_volume = upload<double>("inv_volume", inv_v);
    for (View1<double>* v : {&sc.s0xx, &sc.s0xy, &sc.s0yy, &sc.size0, &sc.a0xx, &sc.a0xy, &sc.a0yy, &sc.reach})
      *v = View1<double>("screen", n);
    sc.broken0 = View1<int>("broken0", n);
    sc.bin_reach = View1<double>("bin_reach", nbin);
    sc.near_reach = View1<double>("near_reach", nbin);
    sc.mode = View1<int>("mode", nbin);
    sc.averages = View1<int>("averages", n);
    return nl;
  }

  double neighbour_volume(int g) const {
    double v = 0;
    for (int q = ptr[std::size_t(g)]; q < ptr[std::size_t(g) + 1]; ++q) v += volume[std::size_t(idx[std::size_t(q)])];
    return v;
  }
  // n·σ̄(g)·n of virials s (3 per cell), written out: Σ S over the neighbours / Σ V.
  double traction(const std::vector<double>& s, int g, int m) const {
    double a[3] = {0, 0, 0};
    for (int q = ptr[std::size_t(g)]; q < ptr[std::size_t(g) + 1]; ++q)
      for (int k = 0; k < 3; ++k) a[k] += s[3 * std::size_t(idx[std::size_t(q)]) + std::size_t(k)];
    const double v = neighbour_volume(g), x = nx[std::size_t(m)], y = ny[std::size_t(m)];
    return (x * x * a[0] + 2 * x * y * a[1] + y * y * a[2]) / v;
  }
  // The largest rise over every cell, by the screen's bound of λ_max(Δσ_h) (no square root).
  double largest_rise(const std::vector<double>& s0, const std::vector<double>& s1) const {
    double r = -1e300;
    for (std::size_t h = 0; h < volume.size(); ++h) {
      const double xx = (s1[3 * h] - s0[3 * h]) / volume[h], xy = (s1[3 * h + 1] - s0[3 * h + 1]) / volume[h],
                   yy = (s1[3 * h + 2] - s0[3 * h + 2]) / volume[h];
      r = std::max(r, 0.5 * (xx + yy) + 0.5 * std::abs(xx - yy) + std::abs(xy));  // the screen's bound of λ_max
    }
    return r;
  }

  std::vector<double> run(const NonlocalStress<double>& nl, const std::vector<double>& s0, const std::vector<double>& s1,
                          const std::vector<int>& cracked, const std::vector<double>& sigma_t) const {
    using device_transfer::upload;
    return on_device(ScreenTrial{nl, upload<double>("s0", s0), upload<double>("s1", s1), upload<double>("nx", nx),
                                 upload<double>("ny", ny), upload<double>("sigma_t", sigma_t),
                                 upload<int>("cracked", cracked), ncell(), int(bin_ptr.size()) - 1, nnormal()},
                     3 * ncell() * nnormal());
  }
};

TEST(NonlocalScreen, NeverClearsABondTheAverageFailsAndClearsAllBelowTheLargestRise) {
  const ScreenScene sc;
  const NonlocalStress<double> nl = sc.on_backend();
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long long cleared_at_traction = 0, cleared_above = 0, trials = 0;
  for (int t = 0; t < 200; ++t) {
    // virials of stresses up to 20 MPa, and changes from 1 Pa to 2 MPa (rises and falls)
    const double change = std::pow(10.0, 6.3 * (t % 7) / 6.0);
    std::vector<double> s0, s1;
    for (int g = 0; g < sc.ncell(); ++g)
      for (int k = 0; k < 3; ++k) {
        const double v = sc.volume[std::size_t(g)];
        s0.push_back(20e6 * u(rng) * v);
        s1.push_back(s0.back() + change * u(rng) * v);
      }
    const std::vector<int> none(std::size_t(sc.ncell()), 0);
    // the strength at the traction of t₁ itself: no bond may be cleared
    std::vector<double> at, above;
    const double rise = sc.largest_rise(s0, s1);
    for (int g = 0; g < sc.ncell(); ++g)
      for (int m = 0; m < sc.nnormal(); ++m) {
        at.push_back(sc.traction(s1, g, m));
        above.push_back(sc.traction(s0, g, m) + std::max(rise, 0.0) + 1.0);  // 1 Pa over the largest rise
      }
    const std::vector<double> got_at = sc.run(nl, s0, s1, none, at), got_above = sc.run(nl, s0, s1, none, above);
    for (std::size_t i = 0; i < at.size(); ++i) {
      ++trials;
      cleared_at_traction += got_at[3 * i] != 0.0;
      cleared_above += got_above[3 * i] != 0.0;
      ASSERT_NEAR(got_at[3 * i + 2], at[i], 1e-8 * 20e6) << "the kernel's average against the one written out, trial " << t;
      ASSERT_EQ(got_at[3 * i + 1], double(screen_bound)) << "no crack: every bin screened";
    }
  }
  EXPECT_EQ(cleared_at_traction, 0) << "of " << trials << " bonds at their strength";
  EXPECT_EQ(cleared_above, trials) << "bonds whose strength lies 1 Pa over the largest rise";
}

TEST(NonlocalScreen, ATightBoundIsNotClearedByItsRounding) {
  // Every cell's stress changes by the same diagonal D, and the normals are along its larger
  // component: then the bound t₀ + λ_max(D) (exact for a diagonal D) is the traction at t₁ itself,
  // and only the margin keeps the rounding of the sums from clearing a bond at its strength.
  ScreenScene sc;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long long cleared = 0, trials = 0;
  for (int t = 0; t < 300; ++t) {
    const double dxx = 2e6 * u(rng), dxy = 0.0, dyy = 2e6 * u(rng);
    sc.nx.assign(8, dxx >= dyy ? 1.0 : 0.0);
    sc.ny.assign(8, dxx >= dyy ? 0.0 : 1.0);
    const NonlocalStress<double> nl = sc.on_backend();
    std::vector<double> s0, s1;
    for (int g = 0; g < sc.ncell(); ++g) {
      const double v = sc.volume[std::size_t(g)], d[3] = {dxx, dxy, dyy};
      for (int k = 0; k < 3; ++k) {
        s0.push_back(20e6 * u(rng) * v);
        s1.push_back(s0.back() + d[k] * v);
      }
    }
    std::vector<double> at;
    for (int g = 0; g < sc.ncell(); ++g)
      for (int m = 0; m < sc.nnormal(); ++m) at.push_back(sc.traction(s1, g, m));
    const std::vector<double> got = sc.run(nl, s0, s1, std::vector<int>(std::size_t(sc.ncell()), 0), at);
    for (std::size_t i = 0; i < at.size(); ++i) {
      ++trials;
      cleared += got[3 * i] != 0.0;
    }
  }
  EXPECT_EQ(cleared, 0) << "of " << trials << " bonds at their strength with the bound exact";
}

TEST(NonlocalScreen, ACellCrackedSinceTheRefreshClearsNoBondOfTheBinsThatSeeIt) {
  ScreenScene sc;
  sc.near_bins = {0, 0, 1};  // bin 0 sees itself only, bin 1 both (a plan where cell 0 … 2 see no bin-1 cell)
  sc.near_ptr = {0, 1, 3};
  const NonlocalStress<double> nl = sc.on_backend();
  const std::vector<double> s(3 * std::size_t(sc.ncell()), 1e6);
  const std::vector<double> strength(std::size_t(sc.ncell() * sc.nnormal()), 1e9);
  // unchanged stresses far below a strength of 1 GPa: every bond cleared, until cell 4 (bin 1) cracks
  const std::vector<double> calm = sc.run(nl, s, s, {0, 0, 0, 0, 0}, strength),
                            got = sc.run(nl, s, s, {0, 0, 0, 0, 1}, strength);
  for (int g = 0; g < sc.ncell(); ++g) {
    const std::size_t o = 3 * std::size_t(g * sc.nnormal());
    EXPECT_EQ(calm[o], 1.0) << "cell " << g;
    EXPECT_EQ(got[o], g < 3 ? 1.0 : 0.0) << "cell " << g << (g < 3 ? ": bin 0 does not see bin 1" : ": bin 1 holds the crack");
    EXPECT_EQ(got[o + 1], double(screen_bound));
  }
}

}  // namespace gbdvib::ktest
