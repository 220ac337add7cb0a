// The XDMF files of a snapshot file: layout and reasons in xdmf_writer.hpp.
#include "host/io/xdmf_writer.hpp"

#include <algorithm>
#include <sstream>

#include "host/case/text_file.hpp"

namespace gbdvib {
namespace {

// Writes the XML of one file; `o` keeps 17 digits, so a time reads back to the same double
// (Xdmf3ReaderT matches a grid to the requested time by equality).
class XdmfText {
 public:
  explicit XdmfText(const std::string& h5) : h5_(xml_escape(h5)) { o_.precision(17); }
  std::ostringstream& out() { return o_; }

  void hdf_item(const std::string& indent, const std::string& dims, const char* type, int precision,
                const std::string& dataset) {
    o_ << indent << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
       << "\" Format=\"HDF\">" << h5_ << ":" << dataset << "</DataItem>\n";
  }
  void attribute(const char* name, const char* kind, const char* center, const std::string& dims, const char* type,
                 int precision, const std::string& dataset) {
    o_ << "          <Attribute Name=\"" << name << "\" AttributeType=\"" << kind << "\" Center=\"" << center
       << "\">\n";
    hdf_item("            ", dims, type, precision, dataset);
    o_ << "          </Attribute>\n";
  }
  // One number for the whole grid, inline: ParaView's field data.
  void field(const char* name, double value) {
    o_ << "          <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
       << "            <DataItem Dimensions=\"1\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << value
       << "</DataItem>\n"
       << "          </Attribute>\n";
  }

 private:
  std::string h5_;
  std::ostringstream o_;
};

}  // namespace

std::string xdmf_legend(const XdmfLegend& g, const std::string& indent) {
  std::string v;
  for (std::size_t i = 0; i < g.names.size(); ++i) v += (i ? ";" : "") + std::to_string(i) + "=" + g.names[i];
  return indent + "<Information Name=\"legend:" + xml_escape(g.array) + "\" Value=\"" + xml_escape(v) + "\"/>\n";
}

const std::vector<std::string>& snapshot_event_names() {
  static const std::vector<std::string> v{"interval", "release", "peak", "post_peak", "failure", "end", "other"};
  return v;
}

int snapshot_event_code(const std::string& event) {
  const std::vector<std::string>& v = snapshot_event_names();
  const auto it = std::find(v.begin(), v.end() - 1, event);
  return int(it - v.begin());
}

std::vector<double> xdmf_times(const std::vector<SnapshotEntry>& entries) {
  std::vector<double> t;
  for (const SnapshotEntry& e : entries)
    t.push_back(t.empty() || e.time > t.back() ? e.time : t.back() + xdmf_time_offset_s);
  return t;
}

void write_snapshots_xdmf(const std::string& path, const SnapshotXdmfLayout& l,
                          const std::vector<SnapshotEntry>& entries, XdmfGeometry geometry) {
  XdmfText x(l.h5);
  std::ostringstream& o = x.out();
  const std::string nn = std::to_string(l.nodes), nc = std::to_string(l.cells), nb = std::to_string(l.bonds);
  const std::vector<double> times = xdmf_times(entries);
  o << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Information Name=\"geometry\" Value=\""
    << (geometry == XdmfGeometry::current ? "current positions: displacement_m is already applied"
                                          : "reference positions: Warp By Vector over displacement_m deforms them")
    << "\"/>\n";
  for (const XdmfLegend& g : l.legends) o << xdmf_legend(g, "    ");
  // The per-snapshot numbers and the node vectors, which both blocks carry (Warp By Vector
  // and Glyph act on the whole data set).
  const auto common = [&](const SnapshotEntry& e) {
    x.attribute("displacement_m", "Vector", "Node", nn + " 3", "Float", 8, e.group + "/displacement_m");
    x.attribute("velocity_m_s", "Vector", "Node", nn + " 3", "Float", 8, e.group + "/velocity_m_s");
    x.field("time_s", e.time);
    x.field("step_index", double(e.step));
    x.field("axial_strain", e.meta.strain);
    x.field("axial_stress_MPa", e.meta.stress * 1e-6);
    x.field("event_code", snapshot_event_code(e.meta.event));
  };
  const auto block = [&](const char* name, const auto& topology_and_attributes) {
    o << "    <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const SnapshotEntry& e = entries[i];
      o << "      <Grid GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "        <Time Value=\"" << times[i] << "\"/>\n"
        << "        <Information Name=\"event\" Value=\"" << xml_escape(e.meta.event) << "\"/>\n"
        << "        <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n";
      topology_and_attributes(e);
      o << "          <Geometry GeometryType=\"XYZ\">\n";
      x.hdf_item("            ", nn + " 3", "Float", 8,
                 geometry == XdmfGeometry::current ? e.group + "/positions_m" : "/mesh/reference_positions_m");
      o << "          </Geometry>\n";
      common(e);
      o << "        </Grid>\n"
        << "      </Grid>\n";
    }
    o << "    </Grid>\n";
  };
  block("cells", [&](const SnapshotEntry& e) {
    o << "          <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << nc << "\">\n";
    x.hdf_item("            ", std::to_string(l.mixed), "Int", 4, "/mesh/topology_mixed");
    o << "          </Topology>\n";
    const std::string& g = e.group;
    x.attribute("damage_fraction", "Scalar", "Cell", nc, "Float", 8, g + "/damage_fraction");
    x.attribute("crack_class", "Scalar", "Cell", nc, "UChar", 1, g + "/cell_crack_class");
    x.attribute("rupture_mask_bits", "Scalar", "Cell", nc, "UInt", 4, g + "/rupture_mask");
    x.attribute("mineral_index", "Scalar", "Cell", nc, "Int", 4, "/mesh/cell_mineral_index");
    x.attribute("grain_index", "Scalar", "Cell", nc, "Int", 4, "/mesh/cell_grain_index");
    x.attribute("interface_cell_flag", "Scalar", "Cell", nc, "UChar", 1, "/mesh/cell_interface_flag");
  });
  block("bonds", [&](const SnapshotEntry& e) {
    o << "          <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << nb << "\" NodesPerElement=\"2\">\n";
    x.hdf_item("            ", nb + " 2", "Int", 4, "/mesh/bond_nodes");
    o << "          </Topology>\n";
    const std::string& g = e.group;
    x.attribute("bond_state_class", "Scalar", "Cell", nb, "UChar", 1, g + "/bond_state");
    x.attribute("crack_face_shear_force_N_per_m", "Scalar", "Cell", nb, "Float", 8,
                g + "/crack_face_shear_force_N_per_m");
    x.attribute("interface_bond_flag", "Scalar", "Cell", nb, "UChar", 1, "/mesh/bond_interface_flag");
  });
  o << "  </Domain>\n"
    << "</Xdmf>\n";
  write_text_file(path, o.str());
}

}  // namespace gbdvib
