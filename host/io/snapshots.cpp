// The snapshot file of a run (HDF5, layout in snapshots.hpp), its XDMF files (written by
// xdmf_writer); the per-bond states, per-cell crack classes and damage from the rupture masks.
#include "host/io/snapshots.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "host/analysis/fragments.hpp"
#include "host/io/h5_writer.hpp"
#include "common/cell_layout.hpp"
#include "host/case/text_file.hpp"
#include "host/io/xdmf_writer.hpp"

namespace gbdvib {
namespace {

const char* const block_dataset[4] = {"/mesh/cells_tri", "/mesh/cells_quad", "/mesh/cells_tri_if",
                                      "/mesh/cells_quad_if"};

std::size_t num_bonds(const HostModel& m) {
  std::size_t n = 0;
  for (const CellBlockHost* b : m.blocks()) n += b->ncell * std::size_t(b->bonds_per_cell());
  return n;
}

// Opens the snapshot file for writing. A program reading it (h5py, `gbdvib pictures`) holds
// HDF5's file lock while it has it open: wait up to about 2 s for it to let go.
std::unique_ptr<H5Writer> open_for_append(const std::string& path) {
  H5E_auto2_t report = nullptr;
  void* report_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &report, &report_data);
  for (int attempt = 0;; ++attempt) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // no HDF5 error stack for an attempt
    try {
      auto w = std::make_unique<H5Writer>(path, H5Mode::append);
      H5Eset_auto2(H5E_DEFAULT, report, report_data);
      return w;
    } catch (const std::runtime_error&) {
      H5Eset_auto2(H5E_DEFAULT, report, report_data);
      if (attempt == 10)
        throw std::runtime_error(path + ": cannot open the snapshot file for writing (does another program, "
                                        "ParaView or h5py, hold it open?)");
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
}

// Sizes of the model, fixed for the life of a file.
struct Counts {
  std::size_t nodes = 0, cells = 0, bonds = 0, mixed = 0;
};

Counts counts_of(const HostModel& m) {
  Counts k;
  k.nodes = m.num_nodes();
  k.cells = m.num_cells();
  k.bonds = num_bonds(m);
  for (const CellBlockHost* b : m.blocks()) k.mixed += b->ncell * std::size_t(b->N + 1);
  return k;
}

// Points and vectors as ParaView takes them: three components, z = 0.
std::vector<double> xyz(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> v(3 * x.size(), 0.0);
  for (std::size_t n = 0; n < x.size(); ++n) v[3 * n] = x[n], v[3 * n + 1] = y[n];
  return v;
}

void write_mesh(H5Writer& w, const HostModel& m) {
  w.group("/mesh");
  w.dataset("/mesh/reference_positions_m", xyz(m.x, m.y), 3, "m (x, y, z = 0)");

  const std::vector<int> mineral = cell_minerals(m);
  std::vector<int> grain, mixed, block_cells, bond_nodes;
  std::vector<std::uint8_t> iface_flag, bond_iface;
  std::vector<std::uint32_t> iface_mask;
  const auto blocks = m.blocks();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const CellBlockHost& b = *blocks[k];
    if (b.nodes.size() != b.ncell * std::size_t(b.N))
      throw std::invalid_argument("SnapshotWriter: block " + std::to_string(k) + " has a ragged node list");
    w.dataset(block_dataset[k], b.nodes.data(), b.ncell, std::size_t(b.N), "node ids per cell, counter-clockwise");
    block_cells.push_back(int(b.ncell));
    const bool interface = !b.iface.empty();
    for (std::size_t c = 0; c < b.ncell; ++c) {
      const int* nd = &b.nodes[c * b.N];
      mixed.push_back(b.N == 3 ? 4 : 5);  // XDMF Triangle, Quadrilateral
      mixed.insert(mixed.end(), nd, nd + b.N);
      grain.push_back(m.node_grain.empty() ? 0 : m.node_grain[nd[0]]);
      const std::uint32_t mask = interface ? b.iface[c] : 0u;
      iface_flag.push_back(k >= 2 ? 1 : 0);
      iface_mask.push_back(mask);
      for (int e = 0; e < b.bonds_per_cell(); ++e) {
        bond_nodes.push_back(nd[bond_end_i(b.N, e)]);
        bond_nodes.push_back(nd[bond_end_j(b.N, e)]);
        bond_iface.push_back(mask >> e & 1u);
      }
    }
  }
  w.dataset("/mesh/block_cells", block_cells, 0, "cells per block: tri, quad, tri_if, quad_if");
  w.dataset("/mesh/topology_mixed", mixed, 0,
            "XDMF Mixed topology: cell type (4 triangle, 5 quadrilateral), then its node ids");
  w.dataset("/mesh/cell_mineral_index", mineral, 0, "mineral index (of the cell's first node's grain)");
  w.dataset("/mesh/cell_grain_index", grain, 0, "grain index (of the cell's first node)");
  w.dataset("/mesh/cell_interface_flag", iface_flag, 0, "1: interface cell (nodes in two or more grains)");
  w.dataset("/mesh/cell_interface_bond_mask", iface_mask, 0, "bit b: bond b is an interface bond");
  w.dataset("/mesh/bond_nodes", bond_nodes, 2, "node ids (i, j) per bond, cells' bonds in CellTopology order");
  w.dataset("/mesh/bond_interface_flag", bond_iface, 0, "1: interface bond (joins two grains)");
  w.dataset("/mesh/node_grain_index", m.node_grain, 0, "grain index");
  w.dataset("/mesh/grain_mineral_index", m.grain_mineral, 0, "mineral index");
  // the lumped masses, so that a reader finds fragments' centres of mass and speeds as the run does
  w.dataset("/mesh/node_mass_kg_per_m", m.mass, 0, "kg per m of thickness (lumped)");
  std::vector<std::string> names;
  for (const Material& mat : m.materials) names.push_back(mat.name);
  w.strings("/mesh/mineral_names", names, "1");
  w.group("/snapshots");
  w.string_attribute(w.file(), "content", "gbdvib snapshots: mesh, then one group per snapshot (snapshots.hpp)");
  w.integer_attribute(w.file(), "format_version", snapshot_format_version);
}

// The mesh in an existing file must be this model's, its format this one.
void check_mesh(const std::string& path, const Counts& k) {
  H5Reader r(path);
  const long long version =
      r.has_attribute(r.file(), "format_version") ? r.integer_attribute(r.file(), "format_version") : 0;
  if (version != snapshot_format_version)
    throw std::runtime_error(path + ": the snapshot file is of format version " + std::to_string(version) +
                             ", this gbdvib writes version " + std::to_string(snapshot_format_version) +
                             " (three-component vectors); remove it or start afresh");
  std::vector<hsize_t> d;
  r.dataset<double>("/mesh/reference_positions_m", &d);
  const std::size_t nodes = d.empty() ? 0 : d[0];
  const std::size_t cells = r.dataset<std::uint32_t>("/mesh/cell_interface_bond_mask").size();
  r.dataset<int>("/mesh/bond_nodes", &d);
  const std::size_t bonds = d.empty() ? 0 : d[0];
  if (nodes != k.nodes || cells != k.cells || bonds != k.bonds)
    throw std::runtime_error(path + ": the snapshot file holds another mesh (" + std::to_string(nodes) + " nodes, " +
                             std::to_string(cells) + " cells) than the run (" + std::to_string(k.nodes) +
                             " nodes, " + std::to_string(k.cells) + " cells); remove it or start afresh");
}

// The snapshots of a file in step order. A group without its attributes (a write killed half
// way) is left out, its name added to *partial when asked.
std::vector<SnapshotEntry> read_entries(const H5Reader& r, std::vector<std::string>* partial = nullptr) {
  std::vector<SnapshotEntry> v;
  const hid_t g = H5Gopen2(r.file(), "/snapshots", H5P_DEFAULT);
  if (g < 0) throw std::runtime_error(r.path() + ": no /snapshots group: not a gbdvib snapshot file");
  H5G_info_t info;
  H5Gget_info(g, &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[64] = {0};
    if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT) < 0) continue;
    const hid_t s = H5Gopen2(g, name, H5P_DEFAULT);
    if (s < 0) continue;
    SnapshotEntry e;
    e.group = std::string("/snapshots/") + name;
    bool complete = true;
    for (const char* a : {"step", "time_s", "event", "strain", "stress_MPa"}) complete = complete && r.has_attribute(s, a);
    if (!complete) {
      H5Gclose(s);
      if (partial) partial->push_back(e.group);
      continue;
    }
    try {
      e.step = r.integer_attribute(s, "step");
      e.time = r.number_attribute(s, "time_s");
      e.meta.event = r.string_attribute(s, "event");
      e.meta.strain = r.number_attribute(s, "strain");
      e.meta.stress = r.number_attribute(s, "stress_MPa") * 1e6;
    } catch (...) {
      H5Gclose(s);
      H5Gclose(g);
      throw;
    }
    H5Gclose(s);
    v.push_back(e);
  }
  H5Gclose(g);
  std::stable_sort(v.begin(), v.end(), [](const SnapshotEntry& a, const SnapshotEntry& b) {
    return a.step != b.step ? a.step < b.step : a.group < b.group;
  });
  return v;
}

}  // namespace

std::vector<int> cell_minerals(const HostModel& m) {
  std::vector<int> v;
  v.reserve(m.num_cells());
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const int n = b->nodes[c * b->N];
      const int g = std::size_t(n) < m.node_grain.size() ? m.node_grain[n] : -1;
      v.push_back(g >= 0 && std::size_t(g) < m.grain_mineral.size() ? m.grain_mineral[g] : 0);
    }
  return v;
}

// The file's bond states are the rupture mask's crack classes.
static_assert(bond_intra_tensile == std::uint8_t(BondCrack::intra_tensile) &&
              bond_inter_tensile == std::uint8_t(BondCrack::inter_tensile) &&
              bond_inter_shear == std::uint8_t(BondCrack::inter_shear));

std::string reference_xdmf_path(const std::string& xdmf_path) {
  const std::filesystem::path p(xdmf_path);
  return (p.parent_path() / (p.stem().string() + "_reference" + p.extension().string())).string();
}

const char* bond_state_name(int s) {
  switch (s) {
    case bond_intact: return "intact";
    case bond_intra_tensile: return "intra-granular tensile";
    case bond_inter_tensile: return "inter-granular tensile";
    default: return "inter-granular shear";
  }
}

std::vector<std::uint8_t> cell_crack_classes(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  if (masks.size() != m.num_cells())
    throw std::invalid_argument("cell_crack_classes: " + std::to_string(masks.size()) + " rupture masks for " +
                                std::to_string(m.num_cells()) + " cells");
  std::vector<std::uint8_t> v;
  v.reserve(masks.size());
  std::size_t cell = 0;
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
      const CrackCounts k = cell_crack_counts(masks[cell], b->iface.empty() ? 0u : b->iface[c], b->bonds_per_cell());
      const long long n[4] = {k.intra_tensile, k.intra_shear, k.inter_tensile, k.inter_shear};
      int best = -1;
      for (int i = 0; i < 4; ++i)
        if (n[i] > 0 && (best < 0 || n[i] > n[best])) best = i;
      v.push_back(std::uint8_t(best + 1));
    }
  return v;
}

std::vector<std::uint8_t> bond_states(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  if (masks.size() != m.num_cells())
    throw std::invalid_argument("bond_states: " + std::to_string(masks.size()) + " rupture masks for " +
                                std::to_string(m.num_cells()) + " cells");
  std::vector<std::uint8_t> v;
  v.reserve(num_bonds(m));
  std::size_t cell = 0;
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c, ++cell) {
      const std::uint32_t mask = masks[cell], iface = b->iface.empty() ? 0u : b->iface[c];
      for (int e = 0; e < b->bonds_per_cell(); ++e) v.push_back(std::uint8_t(bond_crack(mask, iface, e)));
    }
  return v;
}

std::vector<double> cell_damage(const HostModel& m, const std::vector<std::uint32_t>& masks) {
  if (masks.size() != m.num_cells())
    throw std::invalid_argument("cell_damage: " + std::to_string(masks.size()) + " rupture masks for " +
                                std::to_string(m.num_cells()) + " cells");
  std::vector<double> v;
  v.reserve(masks.size());
  std::size_t cell = 0;
  for (const CellBlockHost* b : m.blocks()) {
    const int n = b->bonds_per_cell() + b->angles_per_cell();
    const std::uint32_t bits = (1u << n) - 1u;
    for (std::size_t c = 0; c < b->ncell; ++c, ++cell)
      v.push_back(double(std::bitset<32>(masks[cell] & bits).count()) / n);
  }
  return v;
}

struct SnapshotWriter::Impl {
  std::string h5, xdmf;
  Counts k;
  SnapshotXdmfLayout layout;
  std::vector<double> x0, y0;
  HostModel model;  // blocks' N, ncell and iface masks, for the bond states
  std::vector<SnapshotEntry> entries;
  long long next_index = 0;

  void write_xdmf() const {
    write_snapshots_xdmf(xdmf, layout, entries, XdmfGeometry::current);
    write_snapshots_xdmf(reference_xdmf_path(xdmf), layout, entries, XdmfGeometry::reference);
  }
};

namespace {

// The names of every coded array's values, for the XDMF's legends.
std::vector<XdmfLegend> legends(const HostModel& m) {
  std::vector<XdmfLegend> v(6);
  v[0].array = "mineral_index";
  for (const Material& mat : m.materials) v[0].names.push_back(mat.name);
  v[1].array = "crack_class";
  v[1].names.push_back("intact");
  for (int c = 0; c < 4; ++c) v[1].names.push_back(crack_class_name(c));
  v[2].array = "bond_state_class";
  for (int s = 0; s < 4; ++s) v[2].names.push_back(bond_state_name(s));
  v[3] = {"event_code", snapshot_event_names()};
  v[4] = {"interface_cell_flag", {"grain cell", "interface cell"}};
  v[5] = {"interface_bond_flag", {"grain bond", "interface bond"}};
  return v;
}

}  // namespace

SnapshotWriter::SnapshotWriter(const std::string& h5_path, const std::string& xdmf_path, const HostModel& m,
                               long long resume_after_step)
    : impl_(new Impl) {
  try {
    Impl& d = *impl_;
    d.h5 = h5_path;
    d.xdmf = xdmf_path;
    namespace fs = std::filesystem;
    const fs::path base = fs::path(xdmf_path).parent_path();
    d.k = counts_of(m);
    d.layout.h5 = fs::path(h5_path).lexically_proximate(base.empty() ? fs::path(".") : base).generic_string();
    d.layout.nodes = d.k.nodes;
    d.layout.cells = d.k.cells;
    d.layout.bonds = d.k.bonds;
    d.layout.mixed = d.k.mixed;
    d.layout.legends = legends(m);
    d.x0 = m.x;
    d.y0 = m.y;
    for (int b = 0; b < 4; ++b) {
      const CellBlockHost& src = *m.blocks()[b];
      CellBlockHost& dst = b == 0 ? d.model.tri : b == 1 ? d.model.quad : b == 2 ? d.model.tri_if : d.model.quad_if;
      dst.N = src.N;
      dst.ncell = src.ncell;
      dst.iface = src.iface;
    }
    if (resume_after_step >= 0 && fs::exists(h5_path)) {
      check_mesh(h5_path, d.k);
      std::vector<SnapshotEntry> all;
      std::vector<std::string> partial;
      {
        H5Reader r(h5_path);
        all = read_entries(r, &partial);
      }
      const std::unique_ptr<H5Writer> w = open_for_append(h5_path);
      for (const std::string& g : partial) H5Ldelete(w->file(), g.c_str(), H5P_DEFAULT);
      for (const SnapshotEntry& e : all) {
        if (e.step > resume_after_step) {
          if (H5Ldelete(w->file(), e.group.c_str(), H5P_DEFAULT) < 0)
            throw std::runtime_error(h5_path + ": HDF5: cannot drop the snapshot " + e.group);
        } else {  // numbering goes on after the kept ones: the dropped names are reused
          d.entries.push_back(e);
          d.next_index = std::max(d.next_index, std::stoll(e.group.substr(e.group.rfind('/') + 1)) + 1);
        }
      }
      w->close();
    } else {
      H5Writer w(h5_path);
      w.compress_from(1);
      write_mesh(w, m);
      w.close();
    }
    d.write_xdmf();
  } catch (...) {
    delete impl_;
    throw;
  }
}

SnapshotWriter::~SnapshotWriter() { delete impl_; }

std::size_t SnapshotWriter::count() const { return impl_->entries.size(); }

void SnapshotWriter::set_case_name(const std::string& name) {
  const std::unique_ptr<H5Writer> w = open_for_append(impl_->h5);
  if (H5Aexists(w->file(), "case") > 0) H5Adelete(w->file(), "case");
  w->string_attribute(w->file(), "case", name);
  w->close();
}

void SnapshotWriter::write(const StateSnapshot& st, const SnapshotMeta& meta) {
  Impl& d = *impl_;
  const std::size_t nn = d.k.nodes;
  if (st.x.size() != nn || st.y.size() != nn || st.vx.size() != nn || st.vy.size() != nn ||
      st.rupture_mask.size() != d.k.cells || (!st.shear_force.empty() && st.shear_force.size() != d.k.bonds))
    throw std::invalid_argument(d.h5 + ": a snapshot whose sizes are not the model's (" + std::to_string(st.x.size()) +
                                " positions for " + std::to_string(nn) + " nodes, " +
                                std::to_string(st.rupture_mask.size()) + " masks for " + std::to_string(d.k.cells) +
                                " cells)");
  char name[32];
  std::snprintf(name, sizeof name, "%06lld", d.next_index);
  const std::string g = std::string("/snapshots/") + name;
  const std::vector<double> pos = xyz(st.x, st.y), vel = xyz(st.vx, st.vy);
  std::vector<double> disp(3 * nn, 0.0);
  for (std::size_t n = 0; n < nn; ++n) disp[3 * n] = st.x[n] - d.x0[n], disp[3 * n + 1] = st.y[n] - d.y0[n];
  const std::vector<std::uint8_t> state = bond_states(d.model, st.rupture_mask);
  const std::vector<std::uint8_t> crack_class = cell_crack_classes(d.model, st.rupture_mask);
  const std::vector<double> damage = cell_damage(d.model, st.rupture_mask);
  const std::vector<double> shear = st.shear_force.empty() ? std::vector<double>(d.k.bonds, 0.0) : st.shear_force;
  {
    const std::unique_ptr<H5Writer> wp = open_for_append(d.h5);
    H5Writer& w = *wp;
    w.compress_from(1);
    try {
      w.group(g.c_str());
      w.dataset((g + "/positions_m").c_str(), pos, 3, "m (x, y, z = 0)");
      w.dataset((g + "/displacement_m").c_str(), disp, 3, "m (from the reference positions; z = 0)");
      w.dataset((g + "/velocity_m_s").c_str(), vel, 3, "m/s (z = 0)");
      w.dataset((g + "/damage_fraction").c_str(), damage, 0, "1 (fraction of the cell's bonds and angles ruptured)");
      w.dataset((g + "/cell_crack_class").c_str(), crack_class, 0,
                "0 intact, 1 intra-granular tensile, 2 intra-granular shear, 3 inter-granular tensile, "
                "4 inter-granular shear (the class of most of the cell's ruptures)");
      w.dataset((g + "/rupture_mask").c_str(), st.rupture_mask, 0,
                "bit mask per cell: bonds, then angles, then shear-failed interface bonds from bit 26");
      w.dataset((g + "/bond_state").c_str(), state, 0,
                "0 intact, 1 intra-granular tensile, 2 inter-granular tensile, 3 inter-granular shear");
      w.dataset((g + "/crack_face_shear_force_N_per_m").c_str(), shear, 0, "N/m");
      // the attributes last: a group that has them is complete (read_entries)
      const hid_t grp = H5Gopen2(w.file(), g.c_str(), H5P_DEFAULT);
      if (grp < 0) throw std::runtime_error(d.h5 + ": HDF5: cannot open " + g);
      try {
        w.integer_attribute(grp, "step", st.step);
        w.number_attribute(grp, "time_s", st.time);
        w.string_attribute(grp, "event", meta.event);
        w.number_attribute(grp, "strain", meta.strain);
        w.number_attribute(grp, "stress_MPa", meta.stress * 1e-6);
      } catch (...) {
        H5Gclose(grp);
        throw;
      }
      H5Gclose(grp);
      if (H5Fflush(w.file(), H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(d.h5 + ": HDF5: cannot flush the file");
    } catch (...) {
      H5Ldelete(w.file(), g.c_str(), H5P_DEFAULT);  // no half-written snapshot stays listed
      throw;
    }
    w.close();
  }
  SnapshotEntry e;
  e.group = g;
  e.step = st.step;
  e.time = st.time;
  e.meta = meta;
  d.entries.push_back(e);
  ++d.next_index;
  d.write_xdmf();
}

namespace {

// Per node Σ A/N over its cells (m², reference positions): the weights of a file without masses.
std::vector<double> lumped_areas(const HostModel& m) {
  std::vector<double> a(m.num_nodes(), 0.0);
  for (const CellBlockHost* b : m.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c) {
      const int* nd = &b->nodes[c * b->N];
      double area = 0;
      for (int k = 0; k < b->N; ++k) {
        const int i = nd[k], j = nd[(k + 1) % b->N];
        area += 0.5 * (m.x[i] * m.y[j] - m.x[j] * m.y[i]);
      }
      for (int k = 0; k < b->N; ++k) a[nd[k]] += std::fabs(area) / b->N;
    }
  return a;
}

}  // namespace

SnapshotReader::SnapshotReader(const std::string& h5_path) : path_(h5_path) {
  H5Reader r(h5_path);
  if (!r.exists("/mesh") || !r.exists("/snapshots"))
    throw std::runtime_error(h5_path + ": not a gbdvib snapshot file (no /mesh or /snapshots group)");
  std::vector<hsize_t> d;
  const std::vector<double> xy = r.dataset<double>("/mesh/reference_positions_m", &d);
  components_ = d.size() == 2 ? std::size_t(d[1]) : 0;
  if (components_ != 2 && components_ != 3)
    throw std::runtime_error(h5_path + ": /mesh/reference_positions_m: not 2 or 3 components per node");
  const std::size_t nn = xy.size() / components_;
  model_.x.resize(nn);
  model_.y.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) model_.x[n] = xy[components_ * n], model_.y[n] = xy[components_ * n + 1];
  const std::vector<std::uint32_t> iface = r.dataset<std::uint32_t>("/mesh/cell_interface_bond_mask");
  std::size_t cell = 0;
  for (int k = 0; k < 4; ++k) {
    CellBlockHost& b = k == 0 ? model_.tri : k == 1 ? model_.quad : k == 2 ? model_.tri_if : model_.quad_if;
    b.nodes = r.dataset<int>(block_dataset[k], &d);
    b.N = d.size() == 2 ? int(d[1]) : (k % 2 ? 4 : 3);
    if (b.N != 3 && b.N != 4) throw std::runtime_error(h5_path + ": " + block_dataset[k] + ": cells of " + std::to_string(b.N) + " nodes");
    b.ncell = b.nodes.size() / b.N;
    for (int n : b.nodes)
      if (n < 0 || std::size_t(n) >= nn) throw std::runtime_error(h5_path + ": " + block_dataset[k] + ": node id " + std::to_string(n) + " out of range");
    if (cell + b.ncell > iface.size()) throw std::runtime_error(h5_path + ": fewer interface masks than cells");
    if (k >= 2) b.iface.assign(iface.begin() + cell, iface.begin() + cell + b.ncell);
    cell += b.ncell;
  }
  model_.node_grain = r.dataset<int>("/mesh/node_grain_index");
  model_.grain_mineral = r.dataset<int>("/mesh/grain_mineral_index");
  if (model_.node_grain.size() != nn) throw std::runtime_error(h5_path + ": /mesh/node_grain_index: not one per node");
  if (r.exists("/mesh/node_mass_kg_per_m")) {
    model_.mass = r.dataset<double>("/mesh/node_mass_kg_per_m");
    if (model_.mass.size() != nn) throw std::runtime_error(h5_path + ": /mesh/node_mass_kg_per_m: not one per node");
  } else {
    model_.mass = lumped_areas(model_);  // a file from before the masses were written: equal densities
  }
  for (const std::string& s : r.strings("/mesh/mineral_names")) {
    Material m;
    m.name = s;
    model_.materials.push_back(m);
  }
  if (r.has_attribute(r.file(), "case")) case_name_ = r.string_attribute(r.file(), "case");
  entries_ = read_entries(r);
}

StateSnapshot SnapshotReader::state(std::size_t i) const {
  const SnapshotEntry& e = entries_.at(i);
  H5Reader r(path_);
  StateSnapshot s;
  s.step = e.step;
  s.time = e.time;
  const std::size_t nn = model_.num_nodes();
  const std::vector<double> pos = r.dataset<double>((e.group + "/positions_m").c_str());
  const std::vector<double> vel = r.dataset<double>((e.group + "/velocity_m_s").c_str());
  const std::size_t k = components_;
  if (pos.size() != k * nn || vel.size() != k * nn)
    throw std::runtime_error(path_ + ": " + e.group + ": positions or velocities not one per node");
  s.x.resize(nn), s.y.resize(nn), s.vx.resize(nn), s.vy.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) {
    s.x[n] = pos[k * n], s.y[n] = pos[k * n + 1];
    s.vx[n] = vel[k * n], s.vy[n] = vel[k * n + 1];
  }
  s.rupture_mask = r.dataset<std::uint32_t>((e.group + "/rupture_mask").c_str());
  if (s.rupture_mask.size() != model_.num_cells())
    throw std::runtime_error(path_ + ": " + e.group + "/rupture_mask: not one per cell");
  s.shear_force = r.dataset<double>((e.group + "/crack_face_shear_force_N_per_m").c_str());
  return s;
}

}  // namespace gbdvib
