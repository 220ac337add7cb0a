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
//   n·σ̄(t)·n = n·σ̄(t₀)·n + Σ w_h n·(σ_h(t) − σ_h(t₀))·n ≤ n·σ̄(t₀)·n + max_h λ_max(σ_h(t) − σ_h(t₀)) |n|²,
// and the rounding of the two sums is at most 16 (k + 16) ε Σ w_h (‖σ_h(t)‖ + ‖σ_h(t₀)‖) for rows of
// at most k neighbours (ε of the Real type): a weighted mean again, so within the maximum over h
// of the cell's "reach" r_h = λ_max(Δσ_h) + 16 (k + 16) ε (‖σ_h(t)‖ + ‖σ_h(t₀)‖), each term taken
// by its cheap upper bound (λ_max ≤ m + |d| + |τ|, ‖·‖ ≤ |m| + |d| + |τ|, m and d the mean and
// half difference of the normal components: no square root).
// Every `refresh` steps each cell takes its average exactly and keeps it (σ̄(t₀)); in the steps
// between, each interface cell writes its reach (+∞ once it has cracked since t₀: the intact
// reading's weights change), bins of side ℓ/2 keep the maximum over their cells, and each bin the
// maximum over the bins that hold a neighbour of one of its cells (kernels/nonlocal_plan.cpp). A
// bond is cleared when n·σ̄(t₀)·n + R |n|² < σ̄_n, R its cell's bin's maximum; a cell with a bond
// not cleared takes its average exactly, as before. Every pass writes only its own cell's or bin's
// entries, and maxima are exact in any order: the same bits for any thread count.
#pragma once
#include "compat.hpp"
#include "device_state.hpp"
#include "laws/grain_boundary.hpp"

namespace gbdvib {

// What a bin's cells do this step.
enum NonlocalScreenMode : int {
  screen_bound = 0,    // screened: the average only where the bound does not clear a bond
  screen_refresh = 2,  // the average, kept for the bound of the steps to the next refresh
};

// Upper bounds of λ_max and of the spectral norm of the symmetric 2 × 2 tensor (xx, xy; xy, yy):
// m ± √(d² + xy²) with √(d² + xy²) ≤ |d| + |xy|.
template <class Real>
KOKKOS_INLINE_FUNCTION Real largest_eigenvalue_bound(Real xx, Real xy, Real yy) {
  return Real(0.5) * (xx + yy) + Real(0.5) * km::abs(xx - yy) + km::abs(xy);
}
template <class Real>
KOKKOS_INLINE_FUNCTION Real norm_bound(Real xx, Real xy, Real yy) {
  return Real(0.5) * (km::abs(xx + yy) + km::abs(xx - yy)) + km::abs(xy);
}

template <class Real>
struct NonlocalScreen {
  bool on = false;
  Real margin = 0;                     // 16 (k + 16) ε: the rounding of the sums the bound replaces
  View1<int> bin_of;                   // per interface cell, its bin
  View1<int> bin_ptr, bin_cells;       // CSR: each bin's cells
  View1<int> near_ptr, near_bins;      // CSR: the bins holding a neighbour of each bin's cells
  View1<Real> inv_volume;              // per cell: 1 / V
  View1<Real> s0xx, s0xy, s0yy;        // per cell: its virial at the last refresh
  View1<Real> size0;                   // per cell: the norm bound of its stress then (Pa)
  View1<int> broken0;                  // per cell, the intact reading: its crack flag then
  View1<Real> a0xx, a0xy, a0yy;        // per cell: its averaged virial V(g) σ̄(g) at the last refresh
  View1<Real> reach;                   // per cell: r_h (Pa), +∞ once cracked since the refresh
  View1<Real> bin_reach;               // per bin: the maximum over its cells
  View1<Real> near_reach;              // per bin: the maximum over its near bins
  View1<int> mode;                     // per bin: a NonlocalScreenMode
  View1<int> averages;                 // per cell: the averages its force passes took (the screen's record)

  // The virial pass, cell g of virial S, cracked or not: the snapshot at a refresh, else its reach.
  KOKKOS_INLINE_FUNCTION void record(int g, Real Sxx, Real Sxy, Real Syy, int cracked, bool refresh) const {
    const Real iv = inv_volume(g);
    if (refresh) {
      s0xx(g) = Sxx;
      s0xy(g) = Sxy;
      s0yy(g) = Syy;
      size0(g) = norm_bound(Sxx * iv, Sxy * iv, Syy * iv);
      broken0(g) = cracked;
      return;
    }
    if (cracked != broken0(g)) {
      reach(g) = Kokkos::Experimental::infinity<Real>::value;
      return;
    }
    const Real rise = largest_eigenvalue_bound((Sxx - s0xx(g)) * iv, (Sxy - s0xy(g)) * iv, (Syy - s0yy(g)) * iv);
    reach(g) = rise + margin * (norm_bound(Sxx * iv, Sxy * iv, Syy * iv) + size0(g));
  }

  // Bin k's maximum over its cells (every bin holds one at least).
  KOKKOS_INLINE_FUNCTION void gather_bin(int k) const { bin_reach(k) = maximum(bin_ptr, bin_cells, k, reach); }

  // Bin k's maximum over its near bins (its own among them), and its mode this step.
  KOKKOS_INLINE_FUNCTION void gather_near(int k, bool refresh) const {
    if (!refresh) near_reach(k) = maximum(near_ptr, near_bins, k, bin_reach);
    mode(k) = refresh ? screen_refresh : screen_bound;
  }

  // The maximum of v over row k of a CSR (never empty).
  static KOKKOS_INLINE_FUNCTION Real maximum(const View1<int>& ptr, const View1<int>& list, int k, const View1<Real>& v) {
    Real r = v(list(ptr(k)));
    for (int q = ptr(k) + 1; q < ptr(k + 1); ++q) r = km::max(r, v(list(q)));
    return r;
  }

  KOKKOS_INLINE_FUNCTION int mode_of(int g) const { return mode(bin_of(g)); }

  // Whether the bound clears cell g's bond of cell-reading coefficients (a, b) = n/√V(g) of
  // tension at strength sigma_t: the average cannot fail it this step.
  KOKKOS_INLINE_FUNCTION bool clears(int g, Real a, Real b, Real sigma_t) const {
    const Real t0 = cell_normal_traction(a0xx(g), a0xy(g), a0yy(g), a, b);
    return t0 + near_reach(bin_of(g)) * (a * a + b * b) / inv_volume(g) < sigma_t;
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
