// Local topology of a bond cell of N nodes (3: triangle, 4: quadrilateral): its bonds are all
// node pairs, its angles all pairs of bonds meeting at a node. One ordering shared by the host
// builder and the kernels, so per-bond and per-angle arrays line up.
#pragma once
#include <Kokkos_Core.hpp>

namespace gbdvib {

template <int N>
struct CellTopology;

template <>
struct CellTopology<3> {
  static constexpr int NB = 3, NA = 3;
  // bond b joins nodes (bi, bj), bi < bj
  KOKKOS_INLINE_FUNCTION static int bi(int b) { return b < 2 ? 0 : 1; }
  KOKKOS_INLINE_FUNCTION static int bj(int b) { return b == 0 ? 1 : 2; }
  // angle a: centre ac, ends ai, ak; bonds ab1 (ac–ai) and ab2 (ac–ak)
  KOKKOS_INLINE_FUNCTION static int ac(int a) { return a; }
  KOKKOS_INLINE_FUNCTION static int ai(int a) { return a == 0 ? 1 : 0; }
  KOKKOS_INLINE_FUNCTION static int ak(int a) { return a == 2 ? 1 : 2; }
  KOKKOS_INLINE_FUNCTION static int bond_of(int p, int q) {  // p != q
    const int lo = p < q ? p : q, hi = p < q ? q : p;
    return lo == 0 ? hi - 1 : 2;
  }
};

template <>
struct CellTopology<4> {
  static constexpr int NB = 6, NA = 12;
  // bonds: (0,1) (0,2) (0,3) (1,2) (1,3) (2,3)
  KOKKOS_INLINE_FUNCTION static int bi(int b) { return b < 3 ? 0 : (b < 5 ? 1 : 2); }
  KOKKOS_INLINE_FUNCTION static int bj(int b) { return b < 3 ? b + 1 : (b < 5 ? b - 1 : 3); }
  // angles: centre c = a/3; the other three nodes o0<o1<o2; pairs (o0,o1) (o0,o2) (o1,o2)
  KOKKOS_INLINE_FUNCTION static int other(int c, int m) { return m < c ? m : m + 1; }
  KOKKOS_INLINE_FUNCTION static int ac(int a) { return a / 3; }
  KOKKOS_INLINE_FUNCTION static int ai(int a) { return other(a / 3, a % 3 == 2 ? 1 : 0); }
  KOKKOS_INLINE_FUNCTION static int ak(int a) { return other(a / 3, a % 3 == 0 ? 1 : 2); }
  KOKKOS_INLINE_FUNCTION static int bond_of(int p, int q) {
    const int lo = p < q ? p : q, hi = p < q ? q : p;
    return lo == 0 ? hi - 1 : (lo == 1 ? hi + 1 : 5);
  }
};

}  // namespace gbdvib
