// Fragments and burst metrics from a state: connected components over intact bonds, the main
// body, debris apart from fragments, the fragments ejected out of the free face, the material
// flying out of it whatever it is bonded to, the crater, and the failure area (docs/model.md,
// "Fragments and burst figures").
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

struct FragmentOptions {
  double normal_x = 1.0, normal_y = 0.0;  // outward normal of the free (unloaded) face
  double speed_threshold = 1.0;           // m/s: an ejected fragment moves out faster than this
  // A detached component of fewer nodes than this, or holding no intact cell (every cell of
  // its nodes has a ruptured bond), is debris, not a fragment. 4: the smallest piece that
  // spans a mesh square (one quad, two triangles); single nodes, pairs and a lone triangle are
  // debris.
  int min_fragment_nodes = 4;
  // The original free face, as a distance along the normal (m); NaN: the largest reference
  // x·n of the model's nodes (x = T for the SFUT's right face).
  double face = std::numeric_limits<double>::quiet_NaN();
  // A node is past the face when its current x·n exceeds face + this (m); NaN: half the mean
  // cell size, √(specimen area / cells) / 2, far above the face's elastic bulge.
  double face_tolerance = std::numeric_limits<double>::quiet_NaN();
  // The size class boundary (m²): a fragment of at least this area is large; 0: the mean
  // grain area, specimen area / grains (a homogeneous model is one grain).
  double grain_area = 0.0;
};

// Crack classes counted from rupture masks (grain and interface bonds: docs/model.md, "Grains and
// grain boundaries"): intra-granular tensile (a ruptured grain bond), intra-granular shear (a
// ruptured angle), inter-granular tensile / shear (a ruptured interface bond without / with its
// shear bit).
struct CrackCounts {
  long long intra_tensile = 0, intra_shear = 0, inter_tensile = 0, inter_shear = 0;
};
// The four classes by number, in the pictures' and legends' order (CrackCounts' order), and
// their names.
enum CrackClass { crack_intra_tensile = 0, crack_intra_shear = 1, crack_inter_tensile = 2, crack_inter_shear = 3 };
const char* crack_class_name(int crack_class);  // "intra-granular tensile", …

// Speeds are centre-of-mass speeds along the normal; "ejected" means faster than the threshold.
// Fragment figures (fragments, detached, ejected…) leave debris out.
struct FragmentStats {
  int components = 0;              // connected components over intact bonds (isolated nodes count)
  int fragments = 0;               // the main body and the detached fragments (no debris)
  int main_body_nodes = 0;         // nodes of the heaviest component (the main body)
  double main_body_mass = 0;       // kg per m
  int detached = 0;                // fragments other than the main body
  int ejected = 0;                 // detached fragments moving out faster than the threshold
  double ejected_mass = 0;         // kg per m
  double max_ejection_speed = 0;   // m/s: largest speed over the detached fragments (0: none out)
  double mean_ejection_speed = 0;  // m/s: mass-weighted mean of the same over ejected fragments
  double ejected_kinetic_energy = 0;  // J per m: Σ ½ m v² over the nodes of ejected fragments
  // Debris: detached components of fewer than min_fragment_nodes nodes or with no intact cell.
  int debris = 0, debris_nodes = 0;
  double debris_mass = 0, debris_kinetic_energy = 0;  // kg per m, J per m (moving or not)
  int ejected_debris = 0;          // debris moving out faster than the threshold
  double ejected_debris_mass = 0;  // kg per m
  // Flying: every node moving out faster than the threshold, whatever it is bonded to.
  int flying_nodes = 0;
  double flying_mass = 0, flying_kinetic_energy = 0;  // kg per m, J per m (Σ ½ m |v|²)
  // Crater: cells all of whose nodes are now past the original face (area, m²); depth (m):
  // face − the smallest reference x·n of a node now past it (0 when none).
  double crater_area = 0, crater_depth = 0;
  // Its shape over its cells (host/analysis/crater.hpp): extent along the face and depth of its
  // cells (m), area over their depth × extent (1/2 a triangle, 1 a rectangle), where their
  // deepest part lies along the face (0 … 1).
  double crater_height = 0, crater_cell_depth = 0, crater_fill = 0, crater_apex_fraction = 0;
  // The heaviest ejected fragment (zeros when none): mass, nodes, area (m²), speed.
  double largest_ejected_mass = 0, largest_ejected_area = 0, largest_ejected_speed = 0;
  int largest_ejected_nodes = 0;
  // Ejection speeds by size: ejected fragments smaller than grain_area (small) and not
  // (large), and ejected debris; counts and mass-weighted mean speeds (0 when none).
  double grain_area = 0;           // m²: the class boundary used
  int ejected_small = 0, ejected_large = 0;
  double mean_speed_small = 0, mean_speed_large = 0, mean_speed_debris = 0;
  double failure_area = 0;         // m² (plane area): area of cells with a ruptured bond or angle
  double failure_area_fraction = 0;  // of the specimen's area
  long long tensile_cracks = 0;    // intra-granular tensile + inter-granular tensile
  long long shear_cracks = 0;      // intra-granular shear + inter-granular shear
  double tensile_shear_ratio = 0;  // tensile / shear (0 when no shear crack)
  CrackCounts cracks;              // the four classes behind tensile_cracks and shear_cracks
};

// Per node: the component it belongs to (0 … fragments−1, ordered by the lowest node id).
// `broken` holds one rupture mask per cell in HostModel::blocks() order. O(cells).
std::vector<int> fragment_labels(const HostModel& m, const std::vector<std::uint32_t>& masks);

CrackCounts count_cracks(const HostModel& m, const std::vector<std::uint32_t>& masks);
// The same for one cell: its rupture mask, its interface-bond mask (0 in a grain block) and
// its bonds per cell.
CrackCounts cell_crack_counts(std::uint32_t mask, std::uint32_t iface, int bonds_per_cell);

// One connected component over intact bonds: its nodes, mass (kg per m), momentum (kg·m/s per
// m), kinetic energy Σ ½ m |v|² (J per m), lumped area (m²), and whether it holds an intact
// cell (one with no ruptured bond).
struct Component {
  int nodes = 0;
  double mass = 0, px = 0, py = 0, kinetic = 0, area = 0;
  bool intact = false;
  double speed_along(double nx, double ny) const;  // centre-of-mass speed along a unit vector (m/s)
};
struct Components {
  std::vector<int> label;          // per node: its component (ordered by the lowest node id)
  std::vector<Component> pieces;   // per label
  int main_body = -1;              // the heaviest (ties: the lowest label); -1 for an empty model
  std::vector<double> node_area;   // per node: Σ V/N over its cells (m²)
  double total_area = 0;           // m²
};
// Throws std::invalid_argument when the state does not match the model.
Components find_components(const HostModel& m, const StateSnapshot& st);
// Debris: fewer than o.min_fragment_nodes nodes, or no intact cell.
bool is_debris(const Component& c, const FragmentOptions& o);

// Everything above for one state (fragments follow the bonds; positions serve the crater). The
// main body is the heaviest component (ties: the lowest label), never debris. Areas are the
// lumped node areas, Σ V/N over a node's cells. Throws std::invalid_argument when the state
// does not match the model.
FragmentStats analyse_fragments(const HostModel& m, const StateSnapshot& st, const FragmentOptions& o);
// The same with the state's components `k` (find_components of m and st) found already.
FragmentStats analyse_fragments(const HostModel& m, const StateSnapshot& st, const Components& k,
                                const FragmentOptions& o);

}  // namespace gbdvib
