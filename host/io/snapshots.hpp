// Snapshots of a run for ParaView: one HDF5 file with a group per snapshot (node positions,
// displacements, velocities; per-cell mineral, grain, damage; per-bond state and crack class)
// and XDMF files beside it that ParaView opens as a time series (xdmf_writer.hpp): on the
// current positions (snapshots.xdmf) and on the reference ones (snapshots_reference.xdmf).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

struct SnapshotMeta {
  std::string event;     // "interval", "peak", "release", "failure", "end", "interrupt"
  double strain = 0;     // axial strain (1)
  double stress = 0;     // axial stress (Pa)
};

// The layout of the file (every dataset carries a "unit" attribute; points and vectors have
// three components, z = 0, as ParaView takes them; format_version 1 had two):
//   /mesh: reference_positions_m (nodes × 3); cells_tri, cells_quad, cells_tri_if, cells_quad_if
//     (cells × N node ids per block of HostModel::blocks()); block_cells (4); topology_mixed
//     (XDMF Mixed list of all cells, block order); per cell in block order: cell_mineral_index,
//     cell_grain_index (of the cell's first node), cell_interface_flag, cell_interface_bond_mask
//     (bit b: bond b is an interface bond); per bond (each cell's N(N−1)/2 bonds in
//     CellTopology order, cells in block order): bond_nodes (bonds × 2), bond_interface_flag;
//     node_grain_index, grain_mineral_index, node_mass_kg_per_m (lumped), mineral_names.
//   /snapshots/000000, 000001, …: attributes step, time_s, event, strain, stress_MPa; datasets
//     positions_m, displacement_m, velocity_m_s (nodes × 3), damage_fraction, cell_crack_class,
//     rupture_mask (per cell), bond_state, crack_face_shear_force_N_per_m (per bond).
//   root attributes: content, format_version, case (when set_case_name was called).

constexpr int snapshot_format_version = 2;

class SnapshotWriter {
 public:
  // Creates (truncates) h5_path, xdmf_path and its reference twin (reference_xdmf_path). With
  // resume_after_step >= 0 the existing file is opened instead and every snapshot of a later
  // step is dropped (a restart continues it); a missing file is created, one of another mesh
  // or format version refused. Throws std::runtime_error naming the file.
  SnapshotWriter(const std::string& h5_path, const std::string& xdmf_path, const HostModel& m,
                 long long resume_after_step = -1);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;
  // Adds one snapshot group and rewrites the XDMF (so it is valid after every write). The HDF5
  // file is open only during a write, so other programs can read it between writes.
  void write(const StateSnapshot& st, const SnapshotMeta& meta);
  std::size_t count() const;
  // Names the case in the file (root attribute "case"; the pictures' titles use it).
  void set_case_name(const std::string& name);

 private:
  struct Impl;
  Impl* impl_;
};

// "DIR/snapshots.xdmf" → "DIR/snapshots_reference.xdmf": the XDMF on the reference positions.
std::string reference_xdmf_path(const std::string& xdmf_path);

// Per-bond state (bonds of each cell in CellTopology order, cells in block order).
enum BondState : std::uint8_t { bond_intact = 0, bond_intra_tensile = 1, bond_inter_tensile = 2, bond_inter_shear = 3 };
const char* bond_state_name(int state);  // "intact", "intra-granular tensile", …

// Per-cell crack class: 0 intact, else 1 + the CrackClass (fragments.hpp) of most of the
// cell's ruptures (ties: the lower code), so that angle ruptures (intra-granular shear), which
// no bond shows, are seen per cell.
enum CellCrackClass : std::uint8_t {
  cell_intact = 0, cell_intra_tensile = 1, cell_intra_shear = 2, cell_inter_tensile = 3, cell_inter_shear = 4
};
std::vector<std::uint8_t> cell_crack_classes(const HostModel& m, const std::vector<std::uint32_t>& masks);

// The state of every bond from the rupture masks (one per cell, block order).
std::vector<std::uint8_t> bond_states(const HostModel& m, const std::vector<std::uint32_t>& masks);
// Per cell: the fraction of its bonds and angles ruptured (1).
std::vector<double> cell_damage(const HostModel& m, const std::vector<std::uint32_t>& masks);
// Per cell, block order: the mineral of the grain of its first node.
std::vector<int> cell_minerals(const HostModel& m);

struct SnapshotEntry {
  std::string group;   // "/snapshots/000003"
  long long step = 0;
  double time = 0;     // s
  SnapshotMeta meta;
};

// Reads a snapshot file: the model as far as drawing needs it (reference positions, the blocks'
// cells and interface masks, node grains, grain minerals, mineral names, node masses: from a
// file written before they were, the lumped cell areas in their place) and the snapshots in
// step order; points and vectors of two components (format_version 1) or three. Throws
// std::runtime_error naming the file.
class SnapshotReader {
 public:
  explicit SnapshotReader(const std::string& h5_path);
  const HostModel& model() const { return model_; }
  const std::string& case_name() const { return case_name_; }  // empty when not set
  const std::vector<SnapshotEntry>& entries() const { return entries_; }
  // Positions, velocities, rupture masks and crack-face shear forces of entries()[i].
  StateSnapshot state(std::size_t i) const;

 private:
  std::string path_;
  std::size_t components_ = 3;  // per point and vector: 2 in format_version 1
  HostModel model_;
  std::string case_name_;
  std::vector<SnapshotEntry> entries_;
};

}  // namespace gbdvib
