// The XDMF time series beside a snapshot file (snapshots.hpp), shaped for ParaView 5.11's
// readers (the legacy XDMF reader and Xdmf3ReaderS/T):
//   Domain
//     Information "legend:<array>" per coded array ("0=intact;1=…"): ParaView ignores it, the
//       script scripts/paraview_open.py and people read it
//     Grid "cells" (Temporal) → per snapshot an unnamed Spatial grid with its Time → Uniform "cells"
//     Grid "bonds" (Temporal) → the same for the bonds (one Polyline per bond)
// One temporal collection per block and unnamed per-step grids keep every block's name the
// same at every step in both readers (ExtractBlock with the selector //cells finds it at each
// step); a grid per step holding both blocks, or named steps, makes the readers rename the
// later ones cells[1], cells[2], …  Vectors and geometry have 3 components (z = 0): ParaView's
// Warp By Vector and Glyph take nothing else. Per-snapshot numbers (time, step, strain,
// stress, event code) are Grid-centred attributes, which ParaView shows as field data.
#pragma once
#include <string>
#include <vector>

#include "host/io/snapshots.hpp"

namespace gbdvib {

// The names of a coded array's values: code i is names[i].
struct XdmfLegend {
  std::string array;
  std::vector<std::string> names;
};

// <Information Name="legend:ARRAY" Value="0=NAME;1=NAME;…"/>, indented, with its newline.
std::string xdmf_legend(const XdmfLegend& legend, const std::string& indent);

// What an XDMF file of a snapshot file needs besides its snapshots.
struct SnapshotXdmfLayout {
  std::string h5;  // the HDF5 file as the XDMF names it (relative to the XDMF's folder)
  std::size_t nodes = 0, cells = 0, bonds = 0;
  std::size_t mixed = 0;  // length of /mesh/topology_mixed
  std::vector<XdmfLegend> legends;
};

// Which positions the grids stand on: the current ones (the deformed specimen; displacement_m
// is from the reference, so Warp By Vector would deform it twice) or the reference ones
// (Warp By Vector over displacement_m gives the deformed shape, × its scale factor).
enum class XdmfGeometry { current, reference };

// The time each snapshot is listed at: its time, but one at the time of the one before it (an
// SFUT's release and its first frame are one state) 1 ns after that one, so that no two grids
// share a time (ParaView would show them as one). The HDF5 and the time_s array keep the true time.
std::vector<double> xdmf_times(const std::vector<SnapshotEntry>& entries);
constexpr double xdmf_time_offset_s = 1e-9;

// The event of a snapshot as a number (event_code): its index in snapshot_event_names(), the
// last ("other") for a name not listed.
const std::vector<std::string>& snapshot_event_names();
int snapshot_event_code(const std::string& event);

// Writes the XDMF (atomically: a reader never sees half a file). Throws std::runtime_error
// naming the file.
void write_snapshots_xdmf(const std::string& path, const SnapshotXdmfLayout& layout,
                          const std::vector<SnapshotEntry>& entries, XdmfGeometry geometry);

}  // namespace gbdvib
