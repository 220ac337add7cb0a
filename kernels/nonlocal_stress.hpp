// The nonlocal reading of the grain boundary's stress (grain_boundary.nonlocal_length_mm > 0 with
// contact_stress = "cell"; docs/model.md): an interface bond fails by the traction of the volume
// average of the stress over the interface cells whose centroids lie within ℓ of its cell's,
// σ̄(c) = Σ S(c') / Σ V(c') (S the virial of a cell's forces), instead of its own cell's S(c)/V(c).
// Why: the cell's own stress resolves the stress concentrations at grain corners more sharply
// the finer the mesh, so a stress criterion on it fails the boundary earlier on a finer mesh
// (measured on the friction-calibrated granite: σ_t −9 % from 1 to 0.5 mm, against −3 % with the
// force reading); an average over a fixed length ℓ is the same at every mesh finer than ℓ.
//
// Each step, a pass over the interface cells writes their virials (kernels/cell_forces.hpp in its
// VirialOnly mode: the forces as they act before this step's ruptures), then the force pass reads
// the averages: the same step's stresses, no state carried between steps (restarts unchanged).
// The sums run over a fixed CSR order: the same bits for any thread count. With the tensile
// criterion alone reading the average, kernels/nonlocal_screen.hpp skips it where it provably
// cannot fail a bond (same bits).
//
// With grain_boundary.nonlocal_average = "intact" (ours) the average leaves out the neighbours that
// have a ruptured bond (their state before this step, flagged by the same virial pass): the
// stress the intact material around the cell carries. Why: with every neighbour averaged, a
// cracked cell, whose stress its crack has relieved, dilutes the average of the cells around it,
// so a crack shields its own tip and grows only as the load rises (the calibrated granite in
// tension: 2,588 ruptured bonds at the peak against 104 with the cell's own stress; docs/model.md
// "Nonlocal stress"). Before any rupture the two readings are the same bits.
#pragma once
#include "device_state.hpp"
#include "nonlocal_screen.hpp"

namespace gbdvib {

template <class Real>
struct NonlocalStress {
  // Interface cells by a global index: block tri_if's cells, then quad_if's.
  View1<int> ptr, idx;        // CSR: the cells within ℓ of cell g (g itself included), ascending
  View1<Real> sxx, sxy, syy;  // the virial S of each interface cell at this step (N per m · m)
  View1<Real> scale;          // V(g) / Σ V(g') over its neighbours: Σ S(g') · scale = V(g) σ̄(g)
  View1<double> volume;       // V(g) (m² per m), for the intact reading's own Σ V
  View1<int> broken;          // the intact reading: 1 when cell g had a ruptured bond before this step
  NonlocalScreen<Real> screen;  // the tensile reading's screen: where the average need not be taken

  // The virial the cell reading would read for cell g: V(g) σ̄(g).
  KOKKOS_INLINE_FUNCTION void averaged(int g, Real& Sxx, Real& Sxy, Real& Syy) const {
    Sxx = Sxy = Syy = Real(0);
    for (int q = ptr(g); q < ptr(g + 1); ++q) {
      const int h = idx(q);
      Sxx += sxx(h);
      Sxy += sxy(h);
      Syy += syy(h);
    }
    const Real s = scale(g);
    Sxx *= s;
    Sxy *= s;
    Syy *= s;
  }

  // The intact reading: the neighbours with a ruptured bond left out (g itself never), the volume
  // summed over those kept; with none left out, averaged()'s bits.
  KOKKOS_INLINE_FUNCTION void averaged_intact(int g, Real& Sxx, Real& Sxy, Real& Syy) const {
    Sxx = Sxy = Syy = Real(0);
    double v = 0.0;
    bool left_out = false;
    for (int q = ptr(g); q < ptr(g + 1); ++q) {
      const int h = idx(q);
      if (h != g && broken(h)) {
        left_out = true;
        continue;
      }
      Sxx += sxx(h);
      Sxy += sxy(h);
      Syy += syy(h);
      v += volume(h);
    }
    const Real s = left_out ? Real(volume(g) / v) : scale(g);
    Sxx *= s;
    Sxy *= s;
    Syy *= s;
  }
};

}  // namespace gbdvib
