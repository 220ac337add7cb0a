// The nonlocal average of the interface cells' stress (kernels/nonlocal_stress.hpp) on a hand-made
// neighbourhood, on the backend under test: the intact reading (grain_boundary.nonlocal_average =
// "intact") against a sum written out here in double, and, with no neighbour broken, the bits of
// the average over every neighbour.
#pragma once
#include <gtest/gtest.h>

#include <vector>

#include "kernels/device_transfer.hpp"
#include "kernels/nonlocal_stress.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

struct NonlocalAverageAt {
  NonlocalStress<double> nl;
  int g;
  bool intact;
  KOKKOS_INLINE_FUNCTION void operator()(double* out) const {
    if (intact) nl.averaged_intact(g, out[0], out[1], out[2]);
    else nl.averaged(g, out[0], out[1], out[2]);
  }
};

// Five interface cells: 0 and 1 see each other and 2, 3; 2 sees itself only; 3 sees everyone;
// 4 sees 1 and 3. Virials and volumes all different, so a term taken twice or left out shows.
struct Neighbourhoods {
  std::vector<int> ptr{0, 4, 8, 9, 14, 17};
  std::vector<int> idx{0, 1, 2, 3, 0, 1, 2, 3, 2, 0, 1, 2, 3, 4, 1, 3, 4};
  std::vector<double> sxx{3.0, -1.5, 0.25, 7.0, 2.0}, sxy{0.5, 0.75, -2.0, 1.0, -0.125},
      syy{10.0, 4.0, -3.0, 0.5, 6.0};
  std::vector<double> volume{1.0, 2.5, 0.75, 1.5, 3.0};

  NonlocalStress<double> on_backend(const std::vector<int>& broken) const {
    NonlocalStress<double> nl;
    nl.ptr = device_transfer::upload<int>("ptr", ptr);
    nl.idx = device_transfer::upload<int>("idx", idx);
    nl.sxx = device_transfer::upload<double>("sxx", sxx);
    nl.sxy = device_transfer::upload<double>("sxy", sxy);
    nl.syy = device_transfer::upload<double>("syy", syy);
    nl.volume = device_transfer::upload<double>("volume", volume);
    std::vector<double> scale;
    for (std::size_t g = 0; g + 1 < ptr.size(); ++g) {
      double v = 0;
      for (int q = ptr[g]; q < ptr[g + 1]; ++q) v += volume[std::size_t(idx[std::size_t(q)])];
      scale.push_back(volume[g] / v);
    }
    nl.scale = device_transfer::upload<double>("scale", scale);
    nl.broken = device_transfer::upload<int>("broken", broken);
    return nl;
  }

  // V(g) times the volume average of S/V over g and its neighbours without a ruptured bond.
  std::vector<double> intact_average(int g, const std::vector<int>& broken) const {
    double a[3] = {0, 0, 0}, v = 0;
    for (int q = ptr[std::size_t(g)]; q < ptr[std::size_t(g) + 1]; ++q) {
      const std::size_t h = std::size_t(idx[std::size_t(q)]);
      if (int(h) != g && broken[h]) continue;
      a[0] += sxx[h];
      a[1] += sxy[h];
      a[2] += syy[h];
      v += volume[h];
    }
    const double s = volume[std::size_t(g)] / v;
    return {a[0] * s, a[1] * s, a[2] * s};
  }
};

TEST(NonlocalAverage, IntactLeavesOutTheBrokenNeighboursButNeverTheCellItself) {
  const Neighbourhoods n;
  const std::vector<int> broken{0, 1, 0, 1, 1};  // 3 and 4 are broken themselves and keep their own stress
  const NonlocalStress<double> nl = n.on_backend(broken);
  for (int g = 0; g < 5; ++g) {
    const std::vector<double> got = on_device(NonlocalAverageAt{nl, g, true}, 3), want = n.intact_average(g, broken);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[std::size_t(k)], want[std::size_t(k)], 1e-14 * 20) << "cell " << g << ", component " << k;
  }
  // cell 0 reads 0 and 2 only: (S0 + S2) V0 / (V0 + V2)
  const std::vector<double> c0 = on_device(NonlocalAverageAt{nl, 0, true}, 3);
  EXPECT_NEAR(c0[2], (10.0 - 3.0) * 1.0 / 1.75, 1e-14);
  // and it differs from the average over every neighbour, or the test could not tell them apart
  EXPECT_GT(std::abs(on_device(NonlocalAverageAt{nl, 0, false}, 3)[2] - c0[2]), 1.0);
}

TEST(NonlocalAverage, IntactWithNoBrokenNeighbourIsTheAverageOverAllToTheBit) {
  const Neighbourhoods n;
  const NonlocalStress<double> nl = n.on_backend({0, 0, 0, 0, 0});
  for (int g = 0; g < 5; ++g) {
    const std::vector<double> intact = on_device(NonlocalAverageAt{nl, g, true}, 3),
                              all = on_device(NonlocalAverageAt{nl, g, false}, 3);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(intact[std::size_t(k)], all[std::size_t(k)])) << "cell " << g;
  }
  // a broken cell alone in its neighbourhood reads its own stress either way
  const NonlocalStress<double> lone = n.on_backend({0, 0, 1, 0, 0});
  const std::vector<double> c2 = on_device(NonlocalAverageAt{lone, 2, true}, 3);
  EXPECT_NEAR(c2[0], 0.25, 1e-15);
  EXPECT_NEAR(c2[2], -3.0, 1e-15);
}

}  // namespace gbdvib::ktest
