// The cells' packed path on a host backend: a work item takes kPackWidth consecutive cells and
// runs their elastic step lane by lane in one loop that the compiler vectorizes across cells
// (AVX2: 4 doubles a register). One cell per work item (cell_forces.hpp) compiles to scalar
// arithmetic: 3 square roots, 3 divisions and a rotation polynomial per triangle, the rotation
// an out-of-line call, and stack traffic around them (perf, bench_step at 0.25 mm, 1 thread);
// across cells the same arithmetic fills the SIMD lanes, branch-free.
//
// The lanes cover the common case only: a cell with no rupture so far and none in this step,
// whose bonds all have a finite, nonzero length and rotate within the range of the rotation
// series. Every test the one-cell kernel would branch on is taken in every lane as a flag; a
// lane that fails any of them is redone by the one-cell kernel, which then writes its slots,
// mask and accounts. A lane that passes does the one-cell kernel's IEEE operations in its order
// on the same values (its laws, called alike), so the slots get the one-cell kernel's bits:
// independent of the pack width and of the thread count. Some tests are conservative, never
// wrong: a cell is sent back when an angle's |θ − θ0| > ε_θ although the angle friction (≥ 0)
// may raise its rupture strain, when an angle's λ = 0 (an angle the one-cell kernel skips), and
// when a bond has no length or positions not finite (a blow-up: its NaNs then come out of the
// one-cell kernel's operations).
//
// The force kernel's instances, not its energy mode (sampling steps only). With the interface
// criterion a lane holds only in a cell without interface bonds (a grain cell when the skip is
// off: solver.cpp sends interface blocks, whose cells all have some, to the one-cell kernel
// alone); with crack faces in every cell (the skip off) a lane adds their zero tangential
// force as the one-cell kernel does. So every skip on and off compares like with like. A device
// backend keeps one cell per thread (neighbouring threads take neighbouring cells: coalesced).
#pragma once
#include <type_traits>

#include "cell_forces.hpp"

namespace gbdvib {

constexpr int kPackWidth = 8;  // two AVX2 registers of doubles: the loop's overhead spread over 8 cells
constexpr bool kPackCells = std::is_same<MemSpace, Kokkos::HostSpace>::value;
constexpr double kMaxDouble = 1.7976931348623157e308;  // the largest finite double

template <class Real, int N, bool WithAngles, bool WithInterfaces, bool FacesEverywhere>
struct CellPackForces {
  using Cell = CellForces<Real, N, WithAngles, false, WithInterfaces, FacesEverywhere>;
  using Topo = CellTopology<N>;
  static constexpr int NB = Topo::NB, NA = Topo::NA, W = kPackWidth;

  Cell cell;

  static int packs(int ncell) { return (ncell + W - 1) / W; }

  KOKKOS_INLINE_FUNCTION void operator()(const int p) const {
    const int c0 = p * W, nlane = km::min(W, cell.cb.ncell - c0);
    // The rupture strains by each bond's and angle's material, looked up before the SIMD loop
    // (a byte-indexed gather does not vectorize); the last pack's spare lanes repeat its first
    // cell, and are not written.
    Real eps_r[NB][W], eps_theta[NA][W];
    for (int l = 0; l < W; ++l) {
      const int c = c0 + (l < nlane ? l : 0);
      for (int b = 0; b < NB; ++b) eps_r[b][l] = cell.mat.eps_r(cell.cb.bond_mat(c, b));
      if (WithAngles)
        for (int a = 0; a < NA; ++a) eps_theta[a][l] = cell.mat.eps_theta(cell.cb.angle_mat(c, a));
    }
    Real fx[N][W], fy[N][W];
    int simple[W];
    GBDVIB_SIMD_LOOP
    for (int l = 0; l < W; ++l) simple[l] = lane(c0 + (l < nlane ? l : 0), l, eps_r, eps_theta, fx, fy);
    for (int l = 0; l < nlane; ++l) {
      const int c = c0 + l;
      if (!simple[l]) {
        cell(c);
        continue;
      }
      for (int a = 0; a < N; ++a) {
        const int s = cell_slot(kCellOrder, cell.cb.slot_offset, cell.cb.ncell, N, c, a);
        cell.fx_slot(s) = fx[a][l];
        cell.fy_slot(s) = fy[a][l];
      }
    }
  }

  // Cell c in lane l: cell_forces.hpp's three passes without their branches (its comments
  // say why each is so); the node forces into fx, fy[·][l]; whether the lane holds (else the
  // one-cell kernel redoes the cell).
  KOKKOS_FORCEINLINE_FUNCTION int lane(const int c, const int l, const Real (&eps_r)[NB][W],
                                       const Real (&eps_theta)[NA][W], Real (&fx)[N][W], Real (&fy)[N][W]) const {
    const CellBlock<Real>& cb = cell.cb;
    int ok = cb.rupture_mask(c) == 0u;
    if (WithInterfaces) ok &= int(cb.iface(c) == 0u);
    double px[N], py[N];
    GBDVIB_UNROLL
    for (int a = 0; a < N; ++a) {
      const int nd = cb.nodes(c, a);
      px[a] = cell.x(nd);
      py[a] = cell.y(nd);
    }
    Real vxb[NB], vyb[NB], inv_r[NB], f_over_r[NB], G[NB];
    double dphi[NB];
    GBDVIB_UNROLL
    for (int b = 0; b < NB; ++b) {
      const BondGeometry bg = bond_geometry<N>(px, py, b, vxb, vyb, inv_r);
      const double dx = bg.dx, dy = bg.dy, r2 = bg.r2, inv_rd = bg.inv_r;
      // a bond of no length or of positions not finite (a blow-up) goes back as well: its NaNs
      // then take the one-cell kernel's path to the slots, sign and payload included
      ok &= int(r2 > 0.0) & int(r2 <= kMaxDouble);
      G[b] = Real(0);
      if (WithAngles) {
        double S, C;
        bond_rotation_sin_cos(dx, dy, inv_rd, double(cb.e0x(c, b)), double(cb.e0y(c, b)), S, C);
        ok &= rotation_series_valid(S, C);
        dphi[b] = rotation_series(S);
      }
      const Real L0 = cb.l0(c, b);
      const Real stretch = bond_stretch(r2, inv_rd, L0);
      ok &= !bond_ruptures(stretch, L0, eps_r[b][l]);
      f_over_r[b] = bond_force(cb.A(c, b), stretch) * inv_r[b];
    }
    if (WithAngles) {
      GBDVIB_UNROLL
      for (int a = 0; a < NA; ++a) {
        const int c0 = Topo::ac(a);
        const int b1 = Topo::bond_of(c0, Topo::ai(a)), b2 = Topo::bond_of(c0, Topo::ak(a));
        const Real lam = cb.lambda(c, a);
        // angle_change without its wrap into (−π, π]: in a lane that holds, both rotations are
        // the series' (|Δφ| ≤ asin(1/16) < 0.063), so the wrap never applies
        const Real d = Real(dphi[b2] - dphi[b1]);
        ok &= int(lam != Real(0)) & int(!angle_ruptures(d, eps_theta[a][l]));  // & not &&: no branch
        const Real m = angle_moment(lam, d);
        G[b2] += m;
        G[b1] -= m;
      }
    }
    Real fxl[N], fyl[N];
    GBDVIB_UNROLL
    for (int a = 0; a < N; ++a) fxl[a] = fyl[a] = Real(0);
    GBDVIB_UNROLL
    for (int b = 0; b < NB; ++b) {
      const int i = Topo::bi(b), j = Topo::bj(b);
      Real g = WithAngles ? G[b] * inv_r[b] * inv_r[b] : Real(0);
      if (FacesEverywhere) g += Real(0) * inv_r[b];  // the faces' ft, zero in a cell without ruptures
      const Real qx = km::fma(f_over_r[b], vxb[b], -g * vyb[b]), qy = km::fma(f_over_r[b], vyb[b], g * vxb[b]);
      fxl[i] += qx;
      fyl[i] += qy;
      fxl[j] -= qx;
      fyl[j] -= qy;
    }
    GBDVIB_UNROLL
    for (int a = 0; a < N; ++a) {
      fx[a][l] = fxl[a];
      fy[a][l] = fyl[a];
    }
    return ok;
  }
};

}  // namespace gbdvib
