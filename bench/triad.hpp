// The machine's attainable memory bandwidth: a STREAM-like triad a = b + s·c on the Kokkos
// execution space, the yardstick that the memory-bound kernels are held against
// (bench_step, bench_kernels).
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>

namespace gbdvib::bench {

// Best of `repeats` triads over 3 arrays of n doubles (default 3 × 256 MiB, far beyond the
// caches), in GB/s (1e9 bytes/s), counting 3 × 8 bytes per element (two reads, one write;
// write-allocate traffic not counted, as STREAM does).
inline double triad_gb_s(int n = 32 * 1024 * 1024, int repeats = 5) {
  using Clock = std::chrono::steady_clock;
  Kokkos::View<double*> a("a", n), b("b", n), c("c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    Kokkos::parallel_for("triad", n, KOKKOS_LAMBDA(const int i) { a(i) = b(i) + 0.5 * c(i); });
    Kokkos::fence();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return 3.0 * 8.0 * n / best * 1e-9;
}

}  // namespace gbdvib::bench
