// DetSum (kernels/det_reduce.hpp): the deterministic sum behind every sampled figure. Its sum
// must not depend on the thread count (CTest runs this program at OMP_NUM_THREADS 1 and 2, and
// both must give the bits of the fixed order below) and must be as accurate as a sum in order.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/det_reduce.hpp"
#include "on_device.hpp"

namespace gbdvib::ktest {

// Terms of both signs over eight decades, from a hash of i: a sum whose rounding depends on the
// order, so a sum in another order (a tree, per-thread partials) gives other bits.
struct MixedTerm {
  KOKKOS_INLINE_FUNCTION double operator()(const int i) const {
    const std::uint32_t h = std::uint32_t(i) * 2654435761u;
    const double u = double(h % 1000003u) / 1000003.0 - 0.5;
    const int decade = int(h >> 29);  // 0 … 7
    double scale = 1e-4;
    for (int d = 0; d < decade; ++d) scale *= 10.0;
    return u * scale;
  }
};

// The order DetSum promises: chunks of det_sum_chunk items summed in order, then the chunks' sums
// in order, on the host.
inline double chunked_in_order(int n) {
  const MixedTerm t;
  double total = 0.0;
  for (int c = 0; c * det_sum_chunk < n; ++c) {
    double s = 0.0;
    for (int i = c * det_sum_chunk; i < n && i < (c + 1) * det_sum_chunk; ++i) s += t(i);
    total += s;
  }
  return total;
}

TEST(DetSum, SameBitsAsTheFixedOrderAtAnyThreadCount) {
  DetSum sum;  // one object for all sizes: its buffer grows, and a smaller n after a larger one
  for (const int n : {1, 1023, 1024, 1025, 5 * 1024 + 17, 100000, 3000, 0}) {
    const double s = sum(n, MixedTerm{});
    EXPECT_TRUE(same_bits(s, chunked_in_order(n))) << "n = " << n << ": " << s << " vs " << chunked_in_order(n);
  }
}

// Against a long-double sum: within the bound of a sum in order, (chunk + chunks) u Σ|t| with
// u = 2^-53 (each term passes through at most chunk − 1 additions in its chunk and chunks − 1
// between chunks); a lost or doubled chunk would be off by about Σ|t| / chunks.
TEST(DetSum, WithinTheRoundingBoundOfALongDoubleSum) {
  DetSum sum;
  const MixedTerm t;
  for (const int n : {1025, 100000}) {
    long double ref = 0.0L, abs_sum = 0.0L;
    for (int i = 0; i < n; ++i) {
      ref += t(i);
      abs_sum += std::fabs(t(i));
    }
    const int chunks = (n + det_sum_chunk - 1) / det_sum_chunk;
    const double bound = double(det_sum_chunk + chunks) * std::ldexp(1.0, -53) * double(abs_sum);
    EXPECT_LE(std::fabs(double(sum(n, t) - ref)), bound) << "n = " << n;
    EXPECT_GT(std::fabs(double(ref)), 100 * bound) << "a sum that cancels to nothing proves little";
  }
}

}  // namespace gbdvib::ktest
