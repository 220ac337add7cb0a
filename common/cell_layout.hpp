// The local layout of a bond cell, one definition for the host and the device: its bonds (all
// node pairs), its angles (all pairs of bonds meeting at a node), and the rupture mask that
// records what of it has failed. Per-bond and per-angle arrays, the kernels, the fragment
// analysis, the pictures and the snapshot files all read it from here, so they cannot disagree.
// Plain C++: no Kokkos, callable from device code.
#pragma once
#include <cstdint>

#if defined(__CUDACC__) || defined(__HIPCC__)
#define GBDVIB_HOST_DEVICE __host__ __device__
#else
#define GBDVIB_HOST_DEVICE
#endif

namespace gbdvib {

template <int N>
struct CellTopology;

template <>
struct CellTopology<3> {
  static constexpr int NB = 3, NA = 3;
  // bond b joins nodes (bi, bj), bi < bj
  GBDVIB_HOST_DEVICE static constexpr int bi(int b) { return b < 2 ? 0 : 1; }
  GBDVIB_HOST_DEVICE static constexpr int bj(int b) { return b == 0 ? 1 : 2; }
  // angle a: centre ac, ends ai, ak; bonds ab1 (ac–ai) and ab2 (ac–ak)
  GBDVIB_HOST_DEVICE static constexpr int ac(int a) { return a; }
  GBDVIB_HOST_DEVICE static constexpr int ai(int a) { return a == 0 ? 1 : 0; }
  GBDVIB_HOST_DEVICE static constexpr int ak(int a) { return a == 2 ? 1 : 2; }
  GBDVIB_HOST_DEVICE static constexpr int bond_of(int p, int q) {  // p != q
    return (p < q ? p : q) == 0 ? (p < q ? q : p) - 1 : 2;
  }
};

template <>
struct CellTopology<4> {
  static constexpr int NB = 6, NA = 12;
  // bonds: (0,1) (0,2) (0,3) (1,2) (1,3) (2,3)
  GBDVIB_HOST_DEVICE static constexpr int bi(int b) { return b < 3 ? 0 : (b < 5 ? 1 : 2); }
  GBDVIB_HOST_DEVICE static constexpr int bj(int b) { return b < 3 ? b + 1 : (b < 5 ? b - 1 : 3); }
  // angles: centre c = a/3; the other three nodes o0<o1<o2; pairs (o0,o1) (o0,o2) (o1,o2)
  GBDVIB_HOST_DEVICE static constexpr int other(int c, int m) { return m < c ? m : m + 1; }
  GBDVIB_HOST_DEVICE static constexpr int ac(int a) { return a / 3; }
  GBDVIB_HOST_DEVICE static constexpr int ai(int a) { return other(a / 3, a % 3 == 2 ? 1 : 0); }
  GBDVIB_HOST_DEVICE static constexpr int ak(int a) { return other(a / 3, a % 3 == 0 ? 1 : 2); }
  GBDVIB_HOST_DEVICE static constexpr int bond_of(int p, int q) {
    const int lo = p < q ? p : q, hi = p < q ? q : p;
    return lo == 0 ? hi - 1 : (lo == 1 ? hi + 1 : 5);
  }
};

// The same for a shape known only at run time (N = 3 or 4): the local nodes of bond b and of
// angle a (centre c, ends i and k).
GBDVIB_HOST_DEVICE inline int bond_end_i(int N, int b) { return N == 3 ? CellTopology<3>::bi(b) : CellTopology<4>::bi(b); }
GBDVIB_HOST_DEVICE inline int bond_end_j(int N, int b) { return N == 3 ? CellTopology<3>::bj(b) : CellTopology<4>::bj(b); }
GBDVIB_HOST_DEVICE inline void angle_nodes(int N, int a, int& c, int& i, int& k) {
  if (N == 3) c = CellTopology<3>::ac(a), i = CellTopology<3>::ai(a), k = CellTopology<3>::ak(a);
  else c = CellTopology<4>::ac(a), i = CellTopology<4>::ai(a), k = CellTopology<4>::ak(a);
}

// The order in which the kernels keep a block's per-cell arrays of n entries (its cells' nodes,
// bonds, angles and force slots): the execution space's natural layout (kernels/device_state.hpp).
// cell_major: a cell's entries side by side, entry e of cell c at c·n + e (LayoutRight, a host
// backend's: a core's run of consecutive cells is one stretch of each array); entry_major: entry
// e of every cell side by side, at e·ncell + c (LayoutLeft, CUDA's: adjacent threads take
// adjacent cells, so a warp reads and writes adjacent words). The host's own arrays
// (common/model_arrays.hpp) are cell-major in either case.
enum class CellOrder : std::uint8_t { cell_major, entry_major };

// The force slot of local node a of cell c, in a block of ncell cells of N nodes whose slots
// begin at slot_offset: the one map from (block, cell, node) to slot, for the host's node → slot
// CSR (host/model/model_build.cpp) and the kernels that write the slots alike.
GBDVIB_HOST_DEVICE constexpr int cell_slot(CellOrder order, int slot_offset, int ncell, int N, int c, int a) {
  return slot_offset + (order == CellOrder::entry_major ? a * ncell + c : c * N + a);
}

// The cell whose node writes slot s of that block (s in [slot_offset, slot_offset + ncell·N)).
GBDVIB_HOST_DEVICE constexpr int slot_cell(CellOrder order, int slot_offset, int ncell, int N, int s) {
  return order == CellOrder::entry_major ? (s - slot_offset) % ncell : (s - slot_offset) / N;
}

// The rupture mask of a cell of NB bonds: bit b, bond b ruptured (by ε_r, or an interface
// bond by the contact criterion); bit NB + a, angle a ruptured by ε_θ (an angle whose bond
// ruptured is inactive without its own bit); bit shear_bit0 + b, interface bond b failed in
// shear (set with bit b, never alone). A quad's 6 + 12 bits stay below shear_bit0.
namespace rupture_mask {
constexpr int shear_bit0 = 26;
GBDVIB_HOST_DEVICE constexpr std::uint32_t bond_bits(int nb) { return (1u << nb) - 1u; }
GBDVIB_HOST_DEVICE constexpr std::uint32_t angle_bits(int nb) { return ((1u << (shear_bit0 - nb)) - 1u) << nb; }
// Every bit that records a rupture of a bond or an angle.
constexpr std::uint32_t rupture_bits = (1u << shear_bit0) - 1u;
GBDVIB_HOST_DEVICE constexpr std::uint32_t bond_bit(int b) { return 1u << b; }
GBDVIB_HOST_DEVICE constexpr std::uint32_t angle_bit(int nb, int a) { return 1u << (nb + a); }
GBDVIB_HOST_DEVICE constexpr std::uint32_t shear_bit(int b) { return 1u << (shear_bit0 + b); }
}  // namespace rupture_mask

// A cell's cracks by class (docs/model.md, "Crack classes"), one bit per bond or angle: intra-granular tensile (a
// grain bond by ε_r), intra-granular shear (an angle by ε_θ), inter-granular tensile and shear
// (an interface bond by σ̄_n, by c − σ_n tan φ). `iface` marks the cell's interface bonds.
struct CellCracks {
  std::uint32_t intra_tensile = 0, intra_shear = 0, inter_tensile = 0, inter_shear = 0;
};

GBDVIB_HOST_DEVICE inline CellCracks cell_cracks(std::uint32_t mask, std::uint32_t iface, int nb) {
  using namespace rupture_mask;
  CellCracks k;
  const std::uint32_t inter = mask & iface & bond_bits(nb);
  k.inter_shear = (mask >> shear_bit0) & inter;
  k.inter_tensile = inter & ~k.inter_shear;
  k.intra_tensile = mask & bond_bits(nb) & ~iface;
  k.intra_shear = (mask & angle_bits(nb)) >> nb;
  return k;
}

// One bond's state from its cell's mask: intact, or the class of its crack.
enum class BondCrack : std::uint8_t { intact = 0, intra_tensile = 1, inter_tensile = 2, inter_shear = 3 };

GBDVIB_HOST_DEVICE inline BondCrack bond_crack(std::uint32_t mask, std::uint32_t iface, int b) {
  if (!(mask >> b & 1u)) return BondCrack::intact;
  if (!(iface >> b & 1u)) return BondCrack::intra_tensile;
  return (mask >> (rupture_mask::shear_bit0 + b) & 1u) ? BondCrack::inter_shear : BondCrack::inter_tensile;
}

GBDVIB_HOST_DEVICE inline int popcount(std::uint32_t v) {
  int n = 0;
  for (; v; v &= v - 1) ++n;
  return n;
}

}  // namespace gbdvib
