// Running a law on the backend under test: on_device(f, n) calls f(out) once in a kernel on
// GBDVIB_TEST_EXECSPACE and returns out[0 … n). f is a functor at namespace scope (CUDA's
// device lambdas may not live in GoogleTest's private test bodies). Beside it, on_host(f, n)
// calls the same functor on the host, for the bitwise comparison of the two.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstring>
#include <vector>

#ifndef GBDVIB_TEST_EXECSPACE
#error "GBDVIB_TEST_EXECSPACE names the backend under test (tests/kernels/CMakeLists.txt)"
#endif

namespace gbdvib::ktest {

using TestSpace = GBDVIB_TEST_EXECSPACE;
using TestMem = TestSpace::memory_space;

template <class F>
struct RunOnce {
  F f;
  Kokkos::View<double*, TestMem> out;
  KOKKOS_INLINE_FUNCTION void operator()(const int) const { f(out.data()); }
};

template <class F>
std::vector<double> on_device(const F& f, int n) {
  Kokkos::View<double*, TestMem> out("on_device_out", n);
  Kokkos::parallel_for("on_device", Kokkos::RangePolicy<TestSpace>(0, 1), RunOnce<F>{f, out});
  Kokkos::fence();
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  return std::vector<double>(h.data(), h.data() + n);
}

template <class F>
std::vector<double> on_host(const F& f, int n) {
  std::vector<double> out(n, 0.0);
  f(out.data());
  return out;
}

// The same bits (NaN included), not merely equal values.
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace gbdvib::ktest
