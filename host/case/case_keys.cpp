// The case-file schema. It is written twice, kept in step: kSchema lists the keys allowed (for
// unknown-key errors and --set), and resolve() reads each key with its type, default and range;
// check_schema() checks that resolve() read exactly kSchema's keys, in order.
//
// A case is homogeneous ([material], one material) or a grain case ([[minerals]], one entry per
// mineral, and [grains]); [grain_boundary] belongs to both (its crack-face keys act on every
// ruptured bond). [material] and [[minerals]] exclude each other, and [grains] needs
// [[minerals]]. Every [[minerals]] key is required. Errors name an entry as minerals[i], i
// counted from 1 in the order of the file; --set names it by its name: minerals.quartz.E_GPa=21.
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include "host/case/case_reader.hpp"
#include "host/mesh/mesh.hpp"

namespace gbdvib::case_detail {

namespace fs = std::filesystem;

const std::vector<Section> kSchema = {
    {"case", {"name"}},
    {"geometry", {"height_mm", "thickness_mm"}},
    {"mesh", {"size_mm", "element", "algorithm", "file", "file_unit_m"}},
    {"material", {"name", "E_GPa", "mu", "density_kg_m3", "eps_r", "eps_theta", "angle_friction", "angle_confinement"}},
    {"minerals", {"name", "E_GPa", "mu", "density_kg_m3", "eps_r", "eps_theta", "angle_friction", "angle_confinement", "fraction"}, true},
    {"grains", {"mean_size_mm", "seed", "heterogeneity", "aspect", "direction"}},
    {"grain_boundary",
     {"E_GPa", "mu", "tensile_strength_MPa", "cohesion_MPa", "friction_deg", "kn_MPa_per_mm",
      "ks_kPa_per_mm", "normal_contact", "contact_area", "contact_stress", "stiffness", "width_mm",
      "nonlocal_length_mm", "nonlocal_criteria", "shear_tension_cutoff", "nonlocal_average"}},
    {"model", {"elasticity"}},
    {"loading",
     {"test", "platen_velocity_m_s", "ramp_time_s", "approach_velocity_m_s", "approach_stress_MPa", "platens",
      "damping", "damping_reference",
      "confining_pressure_MPa",
      "confining_ramp_time_s", "confining_hold_time_s", "confining_stage"}},
    {"sfut",
     {"release_fraction", "reference_ucs_MPa", "reference_summary", "damping_after_release",
      "release_speed_m_s", "after_failure_time_s", "ejection_speed_m_s"}},
    {"stop", {"post_peak_fraction", "strain", "time_s", "steps"}},
    {"solver", {"safety_factor", "dt_s", "precision"}},
    {"output",
     {"sample_every", "progress", "snapshot_every_steps", "snapshot_every_strain",
      "snapshot_every_time_s", "snapshot_events", "pictures", "checkpoint_every_steps"}},
};

constexpr std::size_t kMaxMinerals = 255;

std::string join(const std::vector<const char*>& names, const char* quote) {
  std::string s;
  for (const char* n : names) s += (s.empty() ? "" : ", ") + std::string(quote) + n + quote;
  return s;
}

const Section* find_section(std::string_view name) {
  for (const auto& s : kSchema)
    if (name == s.name) return &s;
  return nullptr;
}

bool has_key(const Section& s, std::string_view key) {
  return std::find(s.keys.begin(), s.keys.end(), key) != s.keys.end();
}

std::string unknown_section(const std::string& name) {
  std::vector<const char*> names;
  for (const auto& s : kSchema) names.push_back(s.name);
  return name + ": unknown section; allowed sections: " + join(names) +
         " (and the top-level key include)";
}

std::string unknown_key(const Section& s, const std::string& label, const std::string& key) {
  const std::string sec =
      s.array ? "[[" + std::string(s.name) + "]]" : "[" + std::string(s.name) + "]";
  return label + "." + key + ": unknown key; allowed in " + sec + ": " + join(s.keys);
}

namespace {

bool name_chars(const std::string& s, bool dot) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [&](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-' || (dot && c == '.');
  });
}

// Case names become output folders (out/<name>/): a plain set of characters, not "." or "..".
bool valid_case_name(const std::string& s) { return name_chars(s, true) && s != "." && s != ".."; }
// Mineral names are --set selectors (minerals.<name>.key): no dots.
bool valid_mineral_name(const std::string& s) { return name_chars(s, false); }

// mm → m by dividing by 1000, which is correctly rounded: 100 mm gives exactly the double 0.1.
double mm(double x) { return x / 1000.0; }

const Range kMu{-1, 0.5, true, true};
const Range kStrain{0, 1, true, true};

Material read_material(Reader& r, bool required) {
  const auto def = [&](double x) { return required ? std::nullopt : std::optional<double>(x); };
  Material m;
  m.name = r.string("name", required ? std::nullopt : std::optional<std::string>("feldspar"));
  m.E = r.number("E_GPa", def(8.45), above(0), "GPa") * 1e9;
  m.mu = r.number("mu", def(0.2), kMu, "");
  m.rho = r.number("density_kg_m3", def(2600.0), above(0), "kg/m^3");
  m.eps_r = r.number("eps_r", def(3.6e-3), kStrain, "");
  m.eps_theta = r.number("eps_theta", def(3.06e-3), kStrain, "rad");
  // ours, not the paper's: 0 unless asked for, in a mineral of a required section too
  m.angle_friction = r.number("angle_friction", 0.0, {0, 100, false, true}, "");
  m.angle_confinement = r.number("angle_confinement", 0.0, {0, 100, false, true}, "");
  return m;
}

void read_minerals(Reader& r, CaseSpec& c) {
  const toml::array* a = r.array("minerals");
  if (!a) return;  // the file's "must be an array of tables" error stands
  const std::string& origin = r.origin("minerals");
  if (a->size() < 1 || a->size() > kMaxMinerals)
    r.errors.push_back(origin + ": minerals = " + std::to_string(a->size()) +
                       " entries: must hold 1 to " + std::to_string(kMaxMinerals) +
                       " entries ([[minerals]])");
  bool fractions_ok = !a->empty();
  double sum = 0;
  std::vector<std::string> names, wheres;  // names: "" where not a valid name
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (!(*a)[i].is_table()) {  // reported by the file's check
      fractions_ok = false;
      continue;
    }
    r.in("minerals", static_cast<int>(i));
    Material m = read_material(r, true);
    const Key name_key("minerals", static_cast<int>(i), "name");
    std::string valid;
    if (r.ok(name_key) && !valid_mineral_name(m.name)) {
      r.fail(name_key, "must match [A-Za-z0-9_-]+");
    } else if (r.ok(name_key)) {
      const auto same = std::find(names.begin(), names.end(), m.name);
      if (same != names.end())
        r.fail(name_key, "must be unique; minerals[" + std::to_string(same - names.begin() + 1) +
                             "] has the same name");
      valid = m.name;
    }
    names.push_back(valid);
    const double f = r.number("fraction", std::nullopt, {0, 1, true, false}, "");
    fractions_ok = fractions_ok && r.last().ok;
    if (std::find(wheres.begin(), wheres.end(), r.last().site.where) == wheres.end())
      wheres.push_back(r.last().site.where);
    sum += f;
    c.minerals.push_back(std::move(m));
    c.mineral_fractions.push_back(f);
  }
  if (fractions_ok && !(std::abs(sum - 1.0) <= 1e-6)) {
    std::string where;
    for (const auto& w : wheres) where += (where.empty() ? "" : ", ") + w;
    r.errors.push_back(where + ": minerals.fraction = " + fmt_number(sum) +
                       " (the sum over the [[minerals]] entries): the fractions must sum to 1 "
                       "(within 1e-6)");
  }
}

void read_grains(Reader& r, CaseSpec& c, double H, double T) {
  r.in("grains");
  GrainSettings& g = c.grains;
  const double D = r.number("mean_size_mm", 2.23, above(0), "mm");
  const double D_max = std::min(H, T) / 2;
  if (r.ok({"geometry", "height_mm"}) && r.ok({"geometry", "thickness_mm"}) && D >= D_max)
    r.fail("must be > 0 and < min(height_mm, thickness_mm)/2 = " + fmt_number(D_max) + " (mm)");
  g.mean_size = mm(D);
  g.seed = static_cast<unsigned>(r.integer("seed", 1, 0, 4294967295LL));
  g.heterogeneity = r.number("heterogeneity", 1.0, {0, 1, false, false}, "");
  g.aspect = r.number("aspect", 1.0, {1, 10, false, false}, "long/short axis");
  g.direction_deg = r.number_or_name(
      "direction", "vertical", {{"vertical", 90.0}, {"horizontal", 0.0}}, {0, 180, false, true},
      "must be \"vertical\", \"horizontal\" or a number of degrees in [0, 180) (the long axis "
      "from the x axis)");
}

void read_grain_boundary(Reader& r, CaseSpec& c) {
  r.in("grain_boundary");
  GrainBoundary& b = c.grain_boundary;
  b.E = r.number("E_GPa", 7.11, above(0), "GPa") * 1e9;
  b.mu = r.number_or_name("mu", "mean", {{"mean", -1.0}}, kMu,
                          "must be in (-1, 0.5), or \"mean\" (the mean of the two minerals' mu)");
  b.tensile_strength = r.number("tensile_strength_MPa", 39.75, above(0), "MPa") * 1e6;
  b.cohesion = r.number("cohesion_MPa", 45.0, above(0), "MPa") * 1e6;
  b.friction_deg = r.number("friction_deg", 28.0, {0, 89, false, false}, "degrees");
  b.k_n = r.number("kn_MPa_per_mm", 10.0, above(0), "MPa/mm") * 1e9;  // Pa per m of closure
  b.k_s = r.number("ks_kPa_per_mm", 1.0, above(0), "kPa/mm") * 1e6;   // Pa per m of sliding
  b.normal_contact = r.choice("normal_contact", {"bond", "joint"}, 0) == 0 ? NormalContact::bond
                                                                           : NormalContact::joint;
  // docs/model.md, "Grains and grain boundaries": which reading of A_c and of E_gb
  b.contact_area = r.choice("contact_area", {"tributary", "boundary"}, 0) == 0 ? ContactArea::tributary
                                                                              : ContactArea::boundary;
  b.contact_stress = ContactStress(r.choice("contact_stress", {"force", "traction", "cell"}, 0));
  b.stiffness = r.choice("stiffness", {"layer", "cell"}, 0) == 0 ? BoundaryStiffness::layer : BoundaryStiffness::cell;
  b.width = mm(r.number("width_mm", 0.25, above(0), "mm"));  // the layer reading's w
  b.nonlocal_length = mm(r.number("nonlocal_length_mm", 0.0, at_least(0), "mm"));
  if (b.nonlocal_length > 0 && b.contact_stress != ContactStress::cell)
    r.fail("must be 0 unless grain_boundary.contact_stress = \"cell\" (it averages the cell reading's stress)");
  // docs/model.md, "Nonlocal stress": which criteria read the average
  b.nonlocal_tensile_only = r.choice("nonlocal_criteria", {"both", "tensile"}, 0) == 1;
  if (b.nonlocal_tensile_only && b.nonlocal_length == 0)
    r.fail("\"tensile\" needs grain_boundary.nonlocal_length_mm > 0 (it says which criteria read the nonlocal average)");
  // docs/model.md, "Nonlocal stress": the shear envelope's tension cut-off. Where both criteria
  // read the same stress the tensile one fails a bond before its σ_n passes σ̄_n, so the cut-off
  // is only a choice when the shear criterion reads the cell's own stress.
  b.shear_tension_cutoff = r.boolean("shear_tension_cutoff", false);
  if (b.shear_tension_cutoff && !b.nonlocal_tensile_only)
    r.fail("true needs grain_boundary.nonlocal_criteria = \"tensile\" (where both criteria read one stress the "
           "tensile criterion already cuts the shear envelope off at the tensile strength)");
  // docs/model.md, "Nonlocal stress": which neighbours the average reads
  b.nonlocal_intact = r.choice("nonlocal_average", {"all", "intact"}, 0) == 1;
  if (b.nonlocal_intact && b.nonlocal_length == 0)
    r.fail("\"intact\" needs grain_boundary.nonlocal_length_mm > 0 (it says which neighbours the nonlocal average reads)");
}

// The reference UCS of an SFUT: given, or the peak stress of a UCS run's summary.json (read
// now, so that a missing or unreadable summary stops the case before any work).
double read_reference_ucs(Reader& r, const std::string& summary) {
  fs::path p = fs::path(r.last().site.dir) / summary;
  std::error_code ec;
  p = fs::absolute(p, ec).lexically_normal();
  std::ifstream in(p);
  if (!in) {
    r.fail("must name a UCS run's summary.json (a relative path is taken from the case file's "
           "folder); cannot read " + p.string());
    return 0.0;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "\"peak_stress_MPa\":";
  const auto at = text.find(key);
  double v = 0.0;
  if (at != std::string::npos) v = std::strtod(text.c_str() + at + key.size(), nullptr);
  if (!(v > 0.0)) {
    r.fail(p.string() + " holds no positive peak_stress_MPa: it must be a finished UCS run's summary");
    return 0.0;
  }
  r.set({"sfut", "reference_summary"}, p.string());
  return v * 1e6;
}

void read_sfut(Reader& r, CaseSpec& c) {
  r.in("sfut");
  CaseSpec::Sfut& s = c.sfut;
  s.release_fraction = r.number("release_fraction", 0.8, {0, 1, false, true}, "of the reference UCS");
  const double ucs = r.number("reference_ucs_MPa", 0.0, at_least(0), "MPa; 0: from reference_summary");
  s.reference_ucs = ucs * 1e6;
  s.reference_summary = r.string("reference_summary", "");
  if (!s.reference_summary.empty()) {
    if (ucs > 0)
      r.fail("give either sfut.reference_ucs_MPa or sfut.reference_summary, not both");
    else
      s.reference_ucs = read_reference_ucs(r, s.reference_summary);
  } else if (c.test == TestKind::sfut && !(ucs > 0)) {
    r.fail({"sfut", "reference_ucs_MPa"},
           "must be > 0 when loading.test = \"sfut\" (the right face is released at "
           "sfut.release_fraction of it), or set sfut.reference_summary to a UCS run's summary.json");
  }
  s.damping_after_release = r.number("damping_after_release", 0.05, {0, 1, true, true}, "");
  s.release_speed = r.number("release_speed_m_s", 0.0, {0, 10, false, false},
                             "m/s; 0: the face is freed at once (the paper's)");
  s.after_failure_time = r.number("after_failure_time_s", 2e-3, at_least(0), "s");
  s.ejection_speed = r.number("ejection_speed_m_s", 1.0, above(0), "m/s");
}

// A case with mesh.file takes the specimen's height and thickness (mm, into H and T) from the
// mesh's bounding box: the strain is the platen displacement over the height, and the grains
// fill the thickness x height box. A geometry key given in the case that contradicts the mesh
// is an error rather than a strain off by their ratio.
void take_size_from_mesh(Reader& r, CaseSpec& c, double& H, double& T) {
  MeshExtent e;
  try {
    e = mesh_extent(read_msh(c.mesh_file, c.mesh_file_unit));
  } catch (const std::exception& ex) {
    r.fail(Key{"mesh", "file"}, std::string("must be a readable gmsh .msh file: ") + ex.what());
    return;
  }
  const double H_mesh = e.height() * 1e3, T_mesh = e.width() * 1e3;
  const std::string size = fmt_number(T_mesh) + " mm wide, " + fmt_number(H_mesh) + " mm high";
  constexpr double kTolerance = 0.005;  // relative: a mesh written with rounded coordinates
  bool ok = true;
  for (const auto& [key, given, from_mesh] : {std::tuple{"height_mm", H, H_mesh}, std::tuple{"thickness_mm", T, T_mesh}}) {
    const Key k{"geometry", key};
    if (!r.ok(k)) continue;
    if (r.given(k) && std::abs(given - from_mesh) > kTolerance * from_mesh) {
      r.fail(k, "contradicts mesh.file " + c.mesh_file + " (with mesh.file_unit_m = " + fmt_number(c.mesh_file_unit) +
                    ", the mesh is " + size + "); drop geometry." + key + " (it is taken from the mesh) or give " +
                    fmt_number(from_mesh));
      ok = false;
    } else {
      r.set(k, from_mesh);
    }
  }
  if (!ok) return;
  H = H_mesh, T = T_mesh;
  c.height = mm(H), c.thickness = mm(T);
}

}  // namespace

CaseSpec resolve(Reader& r, const std::string& source_name) {
  CaseSpec c;
  c.source_file = source_name;

  r.in("case");
  c.name = r.string("name", fs::path(source_name).stem().string());
  if (!valid_case_name(c.name)) r.fail("must match [A-Za-z0-9_.-]+ (and not be . or ..)");

  r.in("geometry");
  double H = r.number("height_mm", 100.0, above(0), "mm");
  double T = r.number("thickness_mm", 50.0, above(0), "mm");
  c.height = mm(H);
  c.thickness = mm(T);

  r.in("mesh");
  const double size = r.number("size_mm", 2.0, above(0), "mm");
  c.mesh_size = mm(size);
  c.shape =
      r.choice("element", {"triangle", "quad"}, 0) == 0 ? CellShape::triangle : CellShape::quad;
  // Delaunay: no preferred bond direction; frontal: the equilateral lattice of gmsh's
  // frontal-Delaunay, whose orientation flips with the size (host/mesh/mesh.hpp).
  c.mesh_algorithm =
      r.choice("algorithm", {"delaunay", "frontal"}, 0) == 0 ? MeshAlgorithm::delaunay : MeshAlgorithm::frontal;
  const std::string file = r.string("file", "");
  if (!file.empty()) {
    // From the folder of the file that gave it; absolute, so that the resolved case reads the
    // same mesh from any folder.
    fs::path p = fs::path(r.last().site.dir) / file;
    std::error_code ec;
    p = fs::absolute(p, ec).lexically_normal();
    if (!fs::is_regular_file(p, ec))
      r.fail("must be an existing gmsh .msh file (a relative path is taken from the case "
             "file's folder); not found: " + p.string());
    c.mesh_file = p.string();
    r.set({"mesh", "file"}, c.mesh_file);
  }
  c.mesh_file_unit = r.number("file_unit_m", 1e-3, above(0), "m");
  if (!c.mesh_file.empty() && r.ok({"mesh", "file"}) && r.ok({"mesh", "file_unit_m"})) take_size_from_mesh(r, c, H, T);
  const double size_max = std::min(H, T) / 4;
  // (with mesh.file, size_mm meshes nothing)
  if (c.mesh_file.empty() && r.ok({"geometry", "height_mm"}) && r.ok({"geometry", "thickness_mm"}) && size > size_max)
    r.fail({"mesh", "size_mm"}, "must be > 0 and <= min(height_mm, thickness_mm)/4 = " + fmt_number(size_max) + " (mm)");

  const bool grain_case = r.has("minerals");
  if (!grain_case) {
    r.in("material");
    c.material = read_material(r, false);
  } else if (r.has("material")) {
    r.errors.push_back(r.origin("material") +
                       ": material: not allowed together with [[minerals]] (from " +
                       r.origin("minerals") +
                       "); drop [material]: a grain case takes its "
                       "materials from [[minerals]] (or drop [[minerals]] for a homogeneous case)");
  }
  if (grain_case) {
    read_minerals(r, c);
    read_grains(r, c, H, T);
  } else if (r.has("grains")) {
    r.errors.push_back(r.origin("grains") + ": grains: allowed only in a grain case, with "
                       "[[minerals]]; drop [grains], or add [[minerals]] (e.g. include = "
                       "\"granite.toml\")");
  }
  read_grain_boundary(r, c);

  r.in("model");
  // What E and μ mean (docs/model.md, "Elasticity"): the paper's A and λ as printed, or the
  // plane-strain continuum's constants.
  c.elasticity = r.choice("elasticity", {"paper", "continuum"}, 0) == 0 ? Elasticity::paper : Elasticity::continuum;

  r.in("loading");
  c.test = static_cast<TestKind>(
      r.choice("test", {"uniaxial_compression", "direct_tension", "confined_compression", "sfut"}, 0));
  c.platen_velocity = r.number("platen_velocity_m_s", 0.05, {0, 10, true, false}, "m/s");
  c.ramp_time = r.number("ramp_time_s", 0.0, at_least(0), "s");
  c.approach_velocity = r.number("approach_velocity_m_s", 0.0, {0, 10, false, false},
                                 "m/s; 0: loading.platen_velocity_m_s throughout");
  c.approach_stress = r.number("approach_stress_MPa", 0.0, at_least(0), "MPa") * 1e6;
  if (c.approach_velocity > 0 && !(c.approach_stress > 0) && r.ok({"loading", "approach_stress_MPa"}))
    r.fail({"loading", "approach_stress_MPa"},
           "must be > 0 when loading.approach_velocity_m_s > 0: the axial stress at which the platen slows "
           "from the approach to loading.platen_velocity_m_s (below the first crack)");
  if (c.approach_stress > 0 && !(c.approach_velocity > 0) && r.ok({"loading", "approach_velocity_m_s"}))
    r.fail({"loading", "approach_stress_MPa"},
           "must be 0 unless loading.approach_velocity_m_s > 0 (the platen's speed until that stress)");
  c.platens = r.choice("platens", {"rough", "smooth"}, 0) == 0 ? Platens::rough : Platens::smooth;
  c.damping = r.number("damping", 0.7, {0, 1, false, true}, "");
  // What the local damping acts against (docs/model.md, "Damping"): rest, as the paper's, or
  // the platens' homogeneous stretch.
  c.damping_reference =
      r.choice("damping_reference", {"rest", "platens"}, 0) == 0 ? DampingReference::rest : DampingReference::platens;
  c.confining_pressure = r.number("confining_pressure_MPa", 0.0, at_least(0), "MPa") * 1e6;
  if (c.confining_pressure > 0 && c.test != TestKind::confined_compression && r.ok({"loading", "test"}))
    r.fail("must be 0 unless loading.test = \"confined_compression\" (it is \"" +
           std::string(test_name(c.test)) + "\")");
  c.confining_ramp_time = r.number("confining_ramp_time_s", 1e-3, above(0), "s");
  c.confining_hold_time = r.number("confining_hold_time_s", 5e-4, at_least(0), "s");
  // How the pressure is reached (docs/model.md, "Loading"): "hydrostatic", the lab's (the top face
  // loaded with it too, free of the platen, until the platen starts), or "lateral" (the platen holds
  // the top face meanwhile; the default before stop 34, every earlier confined figure's).
  c.confining_stage =
      r.choice("confining_stage", {"hydrostatic", "lateral"}, 0) == 0 ? ConfiningStage::hydrostatic : ConfiningStage::lateral;

  read_sfut(r, c);
  // The approach ends before the SFUT's release: the face is released, and cracks, at the loading speed.
  const double release = c.sfut.release_fraction * c.sfut.reference_ucs;
  if (c.test == TestKind::sfut && c.approach_velocity > 0 && release > 0 && c.approach_stress >= release &&
      r.ok({"loading", "approach_stress_MPa"}))
    r.fail({"loading", "approach_stress_MPa"},
           "must be below the SFUT's release stress, sfut.release_fraction x the reference UCS = " +
               fmt_number(release * 1e-6) + " MPa");

  r.in("stop");
  c.stop_post_peak_fraction = r.number("post_peak_fraction", 0.3, {0, 1, false, true}, "");
  c.stop_strain = r.number("strain", 0.02, kStrain, "");
  c.stop_time = r.number("time_s", 1.0, above(0), "s");
  c.stop_steps = r.integer("steps", 100000000, 1);

  r.in("solver");
  c.safety_factor = r.number("safety_factor", 0.9, {0, 2, true, false}, "");
  c.dt = r.number("dt_s", 0.0, at_least(0), "s; 0: from the stability bound");
  c.precision =
      r.choice("precision", {"double", "float"}, 0) == 0 ? Precision::f64 : Precision::f32;

  r.in("output");
  c.sample_every = r.integer("sample_every", 200, 1);
  c.progress = r.boolean("progress", true);
  c.snapshot_every_steps = r.integer("snapshot_every_steps", 0, 0);
  c.snapshot_every_strain = r.number("snapshot_every_strain", 0.0, {0, 1, false, true}, "; 0: none");
  c.snapshot_every_time = r.number("snapshot_every_time_s", 0.0, at_least(0), "s; 0: none");
  c.snapshot_events = r.boolean("snapshot_events", true);
  c.pictures = r.boolean("pictures", true);
  c.checkpoint_every_steps = r.integer("checkpoint_every_steps", 0, 0);
  return c;
}

void check_schema(const std::vector<Entry>& entries) {
  const bool grain_case = std::any_of(entries.begin(), entries.end(),
                                      [](const Entry& e) { return e.key.section == "minerals"; });
  int n_minerals = 0;
  for (const auto& e : entries)
    if (e.key.section == "minerals") n_minerals = std::max(n_minerals, e.key.index + 1);
  std::vector<Key> expected;
  for (const auto& s : kSchema) {
    const std::string name = s.name;
    if (grain_case ? name == "material" : (name == "minerals" || name == "grains")) continue;
    for (int i = 0; i < (s.array ? n_minerals : 1); ++i)
      for (const char* k : s.keys) expected.emplace_back(name, s.array ? i : -1, k);
  }
  for (std::size_t i = 0; i < std::max(expected.size(), entries.size()); ++i) {
    if (i >= entries.size())
      throw std::logic_error("case_file: resolve() does not read " + expected[i].label());
    const Key& k = entries[i].key;
    if (i >= expected.size() || k.section != expected[i].section ||
        k.index != expected[i].index || k.key != expected[i].key)
      throw std::logic_error("case_file: resolve() reads " + k.label() + " where kSchema has " +
                             (i < expected.size() ? expected[i].label() : "no more keys"));
  }
}

}  // namespace gbdvib::case_detail

namespace gbdvib {
const char* test_name(TestKind t) {
  switch (t) {
    case TestKind::uniaxial_compression: return "uniaxial_compression";
    case TestKind::direct_tension: return "direct_tension";
    case TestKind::confined_compression: return "confined_compression";
    case TestKind::sfut: return "sfut";
  }
  return "?";
}
}  // namespace gbdvib
