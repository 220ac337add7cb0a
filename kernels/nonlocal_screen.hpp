// The screen of the nonlocal tensile criterion (grain_boundary.nonlocal_criteria = "tensile";
// kernels/nonlocal_stress.hpp): it skips the average over ℓ for the interface cells where it can
// prove that the average cannot fail a bond in tension this step, so that the cell's bonds take
// only their shear check, the same decision, and so the same bits, as taking the average.
// Why: the average is a gather over every interface cell within ℓ (≈ 40 at 1 mm, 4× that at 0.5 mm),
// the largest cost of a step of the calibrated granites (28 % of a 1 mm UCS step, measured by perf),
// while nearly every cell is far from its tensile strength nearly all the time.
//
// The proof. The average is a convex combination of its neighbours' stresses, σ̄(g) = Σ w_h σ_h
// with σ_h = S_h / V_h and w_h = V_h / Σ V ≥ 0 (over every neighbour, or over the intact ones with
// the same weights for as long as none of them cracks). So for a bond of normal n,
//   n·σ̄(t)·n ≤ n·σ̄(t₀)·n + λ_max(σ̄(t) − σ̄(t₀)) |n|² ≤ n·σ̄(t₀)·n + max_h λ_max(σ_h(t) − σ_h(t₀)) |n|²
// (λ_max is convex). Every `refresh` steps each cell takes its average exactly and keeps it
// (σ̄(t₀)); in the steps between, each interface cell writes λ_max of its stress change since then
// (the "rise") and the size of its stress, bins of side ℓ/2 keep their maxima, and each bin the
// maxima over the bins that hold a neighbour of one of its cells (kernels/nonlocal_plan.cpp).
// A bond is safe when n·σ̄(t₀)·n + (rise + margin · size) |n|² < σ̄_n: the margin, 16 (k + 16) ε of
// the Real type for rows of at most k neighbours, covers the rounding of the sums it replaces. A
// cell with an unsafe bond, or with a neighbour cracked since t₀ (the intact reading's weights
// change), takes its average exactly, as before. Every pass writes only its own cell's or bin's
// entries and maxima are exact in any order: the same bits for any thread count.
#pragma once
#include "compat.hpp"
#include "device_state.hpp"
#include "laws/grain_boundary.hpp"

namespace gbdvib {

// What a bin's cells do this step.
enum NonlocalScreenMode : int {
  screen_bound = 0,    // screened: the average only where the bound does not clear a bond
  screen_exact = 1,    // a neighbour cracked since the last refresh: the average, as always
  screen_refresh = 2,  // the average, kept for the bound of the steps to the next refresh
};

// λ_max and the spectral norm of the symmetric 2 × 2 tensor (xx, xy; xy, yy).
template <class Real>
KOKKOS_INLINE_FUNCTION Real largest_eigenvalue(Real xx, Real xy, Real yy) {
  const Real m = Real(0.5) * (xx + yy), d = Real(0.5) * (xx - yy);
  return m + km::sqrt(d * d + xy * xy);
}
template <class Real>
KOKKOS_INLINE_FUNCTION Real spectral_norm(Real xx, Real xy, Real yy) {
  const Real m = Real(0.5) * (xx + yy), d = Real(0.5) * (xx - yy);
  return km::abs(m) + km::sqrt(d * d + xy * xy);
}

template <class Real>
struct NonlocalScreen {
  bool on = false;
  Real margin = 0;                     // 16 (k + 16) ε: the rounding of the sums the bound replaces
  View1<int> bin_of;                   // per interface cell, its bin
  View1<int> bin_ptr, bin_cells;       // CSR: each bin's cells
  View1<int> near_ptr, near_bins;      // CSR: the bins holding a neighbour of each bin's cells
  View1<Real> s0xx, s0xy, s0yy;        // per cell: its virial at the last refresh
  View1<int> broken0;                  // per cell, the intact reading: its crack flag then
  View1<Real> a0xx, a0xy, a0yy;        // per cell: its averaged virial V(g) σ̄(g) at the last refresh
  View1<Real> rise, size;              // per cell: λ_max of σ − σ(t₀); max(‖σ‖, ‖σ(t₀)‖) (Pa)
  View1<int> moved;                    // per cell: cracked since the last refresh
  View1<Real> bin_rise, bin_size;      // per bin: the maxima over its cells
  View1<int> bin_moved;
  View1<Real> near_rise, near_size;    // per bin: the maxima over its near bins
  View1<int> mode;                     // per bin: a NonlocalScreenMode
  View1<int> averages;                 // per cell: the averages its force passes took (the screen's record)

  // The virial pass, cell g of virial S and volume v, cracked or not: the snapshot at a refresh,
  // else its rise and size since then.
  KOKKOS_INLINE_FUNCTION void record(int g, Real Sxx, Real Sxy, Real Syy, double v, int cracked, bool refresh) const {
    const Real inv_v = Real(1.0 / v);
    const Real now = spectral_norm(Sxx * inv_v, Sxy * inv_v, Syy * inv_v);
    if (refresh) {
      s0xx(g) = Sxx;
      s0xy(g) = Sxy;
      s0yy(g) = Syy;
      broken0(g) = cracked;
      rise(g) = Real(0);
      size(g) = now;
      moved(g) = 0;
      return;
    }
    const Real dxx = (Sxx - s0xx(g)) * inv_v, dxy = (Sxy - s0xy(g)) * inv_v, dyy = (Syy - s0yy(g)) * inv_v;
    rise(g) = largest_eigenvalue(dxx, dxy, dyy);
    size(g) = km::max(now, spectral_norm(s0xx(g) * inv_v, s0xy(g) * inv_v, s0yy(g) * inv_v));
    moved(g) = cracked != broken0(g) ? 1 : 0;
  }

  // Bin k's maxima over its cells (every bin holds one at least).
  KOKKOS_INLINE_FUNCTION void gather_bin(int k) const {
    Real r, s;
    int mv;
    maxima(bin_ptr, bin_cells, k, rise, size, moved, r, s, mv);
    bin_rise(k) = r;
    bin_size(k) = s;
    bin_moved(k) = mv;
  }

  // Bin k's maxima over its near bins (its own among them), and its mode this step.
  KOKKOS_INLINE_FUNCTION void gather_near(int k, bool refresh) const {
    Real r, s;
    int mv;
    maxima(near_ptr, near_bins, k, bin_rise, bin_size, bin_moved, r, s, mv);
    near_rise(k) = r;
    near_size(k) = s;
    mode(k) = refresh ? screen_refresh : (mv ? screen_exact : screen_bound);
  }

  // The maxima of (rise, size, moved) over row k of a CSR (never empty).
  static KOKKOS_INLINE_FUNCTION void maxima(const View1<int>& ptr, const View1<int>& list, int k, const View1<Real>& r_of,
                                            const View1<Real>& s_of, const View1<int>& m_of, Real& r, Real& s, int& mv) {
    int q = ptr(k);
    int e = list(q);
    r = r_of(e);
    s = s_of(e);
    mv = m_of(e);
    for (++q; q < ptr(k + 1); ++q) {
      e = list(q);
      r = km::max(r, r_of(e));
      s = km::max(s, s_of(e));
      mv = km::max(mv, m_of(e));
    }
  }

  KOKKOS_INLINE_FUNCTION int mode_of(int g) const { return mode(bin_of(g)); }

  // Whether the bound clears cell g's bond of cell-reading coefficients (a, b) = n/√V(g) of
  // tension at strength sigma_t: the average cannot fail it this step.
  KOKKOS_INLINE_FUNCTION bool clears(int g, Real a, Real b, double v, Real sigma_t) const {
    const int k = bin_of(g);
    const Real t0 = cell_normal_traction(a0xx(g), a0xy(g), a0yy(g), a, b);
    const Real n2 = (a * a + b * b) * Real(v);
    return t0 + (near_rise(k) + margin * near_size(k)) * n2 < sigma_t;
  }

  // The refresh's exact average of cell g, kept.
  KOKKOS_INLINE_FUNCTION void keep(int g, Real Axx, Real Axy, Real Ayy) const {
    a0xx(g) = Axx;
    a0xy(g) = Axy;
    a0yy(g) = Ayy;
  }
};

// The two bin passes, one work item a bin.
template <class Real>
struct NonlocalScreenBins {
  NonlocalScreen<Real> s;
  KOKKOS_INLINE_FUNCTION void operator()(const int k) const { s.gather_bin(k); }
};
template <class Real>
struct NonlocalScreenNear {
  NonlocalScreen<Real> s;
  bool refresh = false;
  KOKKOS_INLINE_FUNCTION void operator()(const int k) const { s.gather_near(k, refresh); }
};

}  // namespace gbdvib
