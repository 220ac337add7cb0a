// A small grain model on a mesh of triangles and quads (all four cell blocks present) and a
// few snapshots of it by hand, with a crack of every class: shared by the snapshot file, the
// failure picture and the `gbdvib pictures` tests.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tests/support/grain_test_case.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"
#include "host/io/snapshots.hpp"
#include "common/cell_layout.hpp"

namespace gbdvib::testing {

// A ruptured piece placed in the fixture: which block and cell, which bit.
struct PlacedCrack {
  int block = 0;
  std::size_t cell = 0;   // within the block
  std::size_t global = 0; // in block order over all blocks
  int bond = -1;          // the bond (or −1 for an angle)
  int angle = -1;
};

struct SnapshotFixture {
  CaseSpec cs;
  Mesh mesh;
  GrainModel gm;
  std::vector<StateSnapshot> states;
  std::vector<SnapshotMeta> metas;
  // in the last state: one crack per class (CrackClass order: intra tensile, intra shear,
  // inter tensile, inter shear), in four different cells
  PlacedCrack crack[4];
  const HostModel& model() const { return gm.model; }
};

// A 10 × 20 mm quad mesh with every other quad split into two triangles.
inline Mesh mixed_mesh(double w, double h, double size) {
  const Mesh q = mesh_rectangle(w, h, size, CellShape::quad);
  Mesh m;
  m.x = q.x;
  m.y = q.y;
  for (std::size_t c = 0; c < q.num_quad(); ++c) {
    const int* n = &q.quad[4 * c];
    if (c % 2) {
      m.tri.insert(m.tri.end(), {n[0], n[1], n[2]});
      m.tri.insert(m.tri.end(), {n[0], n[2], n[3]});
    } else {
      m.quad.insert(m.quad.end(), n, n + 4);
    }
  }
  return m;
}

inline std::size_t block_start(const HostModel& m, int block) {
  std::size_t s = 0;
  for (int b = 0; b < block; ++b) s += m.blocks()[b]->ncell;
  return s;
}

// The first interface bond of cell `from` or later of an interface block, its cell in *cell.
inline int find_interface_bond(const CellBlockHost& b, std::size_t from, std::size_t* cell) {
  for (std::size_t c = from; c < b.ncell; ++c)
    for (int e = 0; e < b.bonds_per_cell(); ++e)
      if (b.iface[c] >> e & 1u) {
        *cell = c;
        return e;
      }
  throw std::logic_error("fixture: no interface bond");
}

inline SnapshotFixture make_snapshot_fixture() {
  SnapshotFixture f;
  CaseSpec& cs = f.cs;
  cs = small_case();  // the grain tests' minerals and specimen, coarser grains and mesh
  cs.name = "snapshot_fixture";
  cs.source_file.clear();
  cs.mesh_size = 1e-3;
  cs.grains.mean_size = 4e-3;
  cs.grains.seed = 7;
  f.mesh = mixed_mesh(cs.thickness, cs.height, cs.mesh_size);
  f.gm = build_case_model(cs, f.mesh);
  const HostModel& m = f.gm.model;
  for (const CellBlockHost* b : m.blocks())
    if (b->ncell < 4) throw std::logic_error("fixture: a block with fewer than 4 cells");

  // the cracks: an intra-granular tensile bond and a ruptured angle in grain cells a third and
  // two thirds into the triangle block; an interface bond failed in tension and one in shear
  f.crack[0].block = 0, f.crack[0].cell = m.tri.ncell / 3, f.crack[0].bond = 0;
  f.crack[1].block = 0, f.crack[1].cell = 2 * m.tri.ncell / 3, f.crack[1].angle = 1;
  std::size_t c2 = 0, c3 = 0;
  f.crack[2].block = 2, f.crack[2].bond = find_interface_bond(m.tri_if, m.tri_if.ncell / 4, &c2), f.crack[2].cell = c2;
  f.crack[3].block = 3, f.crack[3].bond = find_interface_bond(m.quad_if, m.quad_if.ncell / 2, &c3), f.crack[3].cell = c3;
  for (PlacedCrack& c : f.crack) c.global = block_start(m, c.block) + c.cell;

  const std::size_t nn = m.num_nodes(), nb = [&] {
    std::size_t n = 0;
    for (const CellBlockHost* b : m.blocks()) n += b->ncell * b->bonds_per_cell();
    return n;
  }();
  const double strains[3] = {0.0, 0.002, 0.004};
  const long long steps[3] = {0, 1500, 3000};
  const char* events[3] = {"interval", "peak", "end"};
  for (int s = 0; s < 3; ++s) {
    StateSnapshot st;
    st.step = steps[s];
    st.time = 1e-7 * double(steps[s]);
    st.x.resize(nn), st.y.resize(nn), st.vx.resize(nn), st.vy.resize(nn);
    for (std::size_t n = 0; n < nn; ++n) {
      // axial shortening with some lateral bulging
      st.x[n] = m.x[n] + 0.25 * strains[s] * (m.x[n] - 0.5 * cs.thickness);
      st.y[n] = m.y[n] * (1 - strains[s]);
      st.vx[n] = 0.1 * s + 1e-3 * double(n % 7);
      st.vy[n] = -0.2 * s - 1e-3 * double(n % 5);
    }
    st.rupture_mask.assign(m.num_cells(), 0u);
    st.shear_force.assign(nb, 0.0);
    if (s >= 1) {  // the tensile cracks at the peak, the shear ones by the end
      st.rupture_mask[f.crack[0].global] |= 1u << f.crack[0].bond;
      st.rupture_mask[f.crack[2].global] |= 1u << f.crack[2].bond;
    }
    if (s >= 2) {
      st.rupture_mask[f.crack[1].global] |= 1u << (m.tri.bonds_per_cell() + f.crack[1].angle);
      st.rupture_mask[f.crack[3].global] |=
          (1u << f.crack[3].bond) | (1u << (rupture_mask::shear_bit0 + f.crack[3].bond));
      for (std::size_t k = 0; k < nb; k += 97) st.shear_force[k] = 1e3 * double(k % 13) - 5e3;
    }
    f.states.push_back(st);
    f.metas.push_back(SnapshotMeta{events[s], strains[s], 40e6 * s});
  }
  return f;
}

}  // namespace gbdvib::testing
