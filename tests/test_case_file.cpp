// The case-file reader: one test per kind of bad input (each must give exactly one error line
// that names the file or --set, the key, the value and what is allowed), then the good paths.
#include "host/case_file.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using gbdvib::CaseError;
using gbdvib::CaseSpec;
using gbdvib::parse_case;

namespace {

const std::string kFile = "cases/x.toml";

// A fresh folder for the mesh files the tests write, made once per test program and removed
// at its exit.
const fs::path& temp_dir() {
  struct Dir {
    fs::path path;
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir{[] {
    std::string tmpl = (fs::temp_directory_path() / "gbdvib_case_file_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    return fs::path(tmpl);
  }()};
  return dir.path;
}

CaseSpec parse(const std::string& text, const std::vector<std::string>& sets = {}) {
  return parse_case(text, kFile, sets, temp_dir().string());
}

// The error lines of a case that must fail.
std::vector<std::string> errors_of(const std::string& text, const std::vector<std::string>& sets) {
  try {
    parse(text, sets);
  } catch (const CaseError& e) {
    return e.lines;
  }
  ADD_FAILURE() << "no CaseError for:\n" << text;
  return {};
}

// The case fails with exactly one line, and that line holds every one of `parts`.
void expect_one(const std::string& text, const std::vector<std::string>& parts,
                const std::vector<std::string>& sets = {}) {
  const auto lines = errors_of(text, sets);
  ASSERT_EQ(lines.size(), 1u) << ::testing::PrintToString(lines);
  for (const auto& p : parts)
    EXPECT_NE(lines[0].find(p), std::string::npos) << "'" << p << "' not in: " << lines[0];
}

// The fields of a Material / GrainBoundary: equal to the bit (a round trip), or within 4 ulps
// (values from the paper, converted to SI).
void expect_same_double(double a, double b, bool exact, const char* what) {
  if (exact) EXPECT_EQ(a, b) << what;
  else EXPECT_DOUBLE_EQ(a, b) << what;
}

void expect_material(const gbdvib::Material& a, const gbdvib::Material& b, bool exact = false) {
  EXPECT_EQ(a.name, b.name);
  expect_same_double(a.E, b.E, exact, "E");
  expect_same_double(a.mu, b.mu, exact, "mu");
  expect_same_double(a.rho, b.rho, exact, "rho");
  expect_same_double(a.eps_r, b.eps_r, exact, "eps_r");
  expect_same_double(a.eps_theta, b.eps_theta, exact, "eps_theta");
}

void expect_grain_boundary(const gbdvib::GrainBoundary& a, const gbdvib::GrainBoundary& b,
                           bool exact = false) {
  expect_same_double(a.E, b.E, exact, "E_gb");
  expect_same_double(a.mu, b.mu, exact, "mu_gb");
  expect_same_double(a.tensile_strength, b.tensile_strength, exact, "tensile_strength");
  expect_same_double(a.cohesion, b.cohesion, exact, "cohesion");
  expect_same_double(a.friction_deg, b.friction_deg, exact, "friction_deg");
  expect_same_double(a.k_n, b.k_n, exact, "k_n");
  expect_same_double(a.k_s, b.k_s, exact, "k_s");
  EXPECT_EQ(a.normal_contact, b.normal_contact);
}

}  // namespace

// ---- shape and type ----

TEST(CaseFileBad, UnknownSection) {
  expect_one("[geometri]\nheight_mm = 1\n",
             {kFile + ": geometri: unknown section", "case, geometry, mesh, material"});
}
TEST(CaseFileBad, UnknownKey) {
  expect_one("[mesh]\nelemnt = \"quad\"\n",
             {kFile + ": mesh.elemnt: unknown key; allowed in [mesh]: size_mm, element, file, "
                      "file_unit_m"});
}
TEST(CaseFileBad, SectionNotATable) {
  expect_one("mesh = 3\n", {kFile + ": mesh = 3: must be a table"});
}
TEST(CaseFileBad, StringForNumber) {
  expect_one("[geometry]\nheight_mm = \"abc\"\n",
             {kFile + ": geometry.height_mm = \"abc\": must be a number (mm)"});
}
TEST(CaseFileBad, NumberForString) {
  expect_one("[material]\nname = 5\n", {kFile + ": material.name = 5: must be a string"});
}
TEST(CaseFileBad, FloatForIntegerSteps) {
  expect_one("[stop]\nsteps = 1.5\n", {kFile + ": stop.steps = 1.5: must be an integer >= 1"});
}
TEST(CaseFileBad, NonBoolProgress) {
  expect_one("[output]\nprogress = \"yes\"\n",
             {kFile + ": output.progress = \"yes\": must be true or false"});
}
TEST(CaseFileBad, NonFiniteNumber) {
  expect_one("[geometry]\nheight_mm = inf\n", {kFile + ": geometry.height_mm = inf: must be > 0"});
}
TEST(CaseFileBad, BadCaseName) {
  expect_one("[case]\nname = \"a b\"\n", {kFile + ": case.name = \"a b\": must match [A-Za-z0-9_.-]+"});
}

// ---- out of range: the value as written (1e-3 stays 1e-3) and the allowed range ----

TEST(CaseFileBad, EZero) {
  expect_one("[material]\nE_GPa = 0\n", {kFile + ": material.E_GPa = 0: must be > 0 (GPa)"});
}
TEST(CaseFileBad, MuHalf) {
  expect_one("[material]\nmu = 0.5\n", {kFile + ": material.mu = 0.5: must be in (-1, 0.5)"});
}
TEST(CaseFileBad, MuMinusOne) {
  expect_one("[material]\nmu = -1\n", {kFile + ": material.mu = -1: must be in (-1, 0.5)"});
}
TEST(CaseFileBad, MuPointSeven) {
  expect_one("[material]\nmu = 0.7\n", {kFile + ": material.mu = 0.7: must be in (-1, 0.5)"});
}
TEST(CaseFileBad, DensityZero) {
  expect_one("[material]\ndensity_kg_m3 = 0.0\n",
             {kFile + ": material.density_kg_m3 = 0.0: must be > 0 (kg/m^3)"});
}
TEST(CaseFileBad, EpsRZero) {
  expect_one("[material]\neps_r = 0\n", {kFile + ": material.eps_r = 0: must be in (0, 1)"});
}
TEST(CaseFileBad, EpsThetaNegative) {
  expect_one("[material]\neps_theta = -1e-3\n",
             {kFile + ": material.eps_theta = -1e-3: must be in (0, 1) (rad)"});
}
TEST(CaseFileBad, SizeZero) {
  expect_one("[mesh]\nsize_mm = 0\n", {kFile + ": mesh.size_mm = 0: must be > 0 (mm)"});
}
TEST(CaseFileBad, SizeTooLarge) {
  expect_one("[mesh]\nsize_mm = 13\n",
             {kFile + ": mesh.size_mm = 13: must be > 0 and <= min(height_mm, thickness_mm)/4 = 12.5"});
}
TEST(CaseFileBad, DefaultSizeTooLargeForSmallSpecimen) {
  expect_one("[geometry]\nheight_mm = 4\n",
             {kFile + ": mesh.size_mm = 2.0 (the default): must be > 0 and <= ", "= 1 (mm)"});
}
TEST(CaseFileBad, HeightZero) {
  expect_one("[geometry]\nheight_mm = 0\n", {kFile + ": geometry.height_mm = 0: must be > 0 (mm)"});
}
TEST(CaseFileBad, ThicknessNegative) {
  expect_one("[geometry]\nthickness_mm = -50\n",
             {kFile + ": geometry.thickness_mm = -50: must be > 0 (mm)"});
}
TEST(CaseFileBad, DampingOne) {
  expect_one("[loading]\ndamping = 1\n", {kFile + ": loading.damping = 1: must be in [0, 1)"});
}
TEST(CaseFileBad, DampingNegative) {
  expect_one("[loading]\ndamping = -0.1\n", {kFile + ": loading.damping = -0.1: must be in [0, 1)"});
}
TEST(CaseFileBad, SafetyFactorZero) {
  expect_one("[solver]\nsafety_factor = 0\n",
             {kFile + ": solver.safety_factor = 0: must be in (0, 2]"});
}
TEST(CaseFileBad, SafetyFactorAboveTwo) {
  expect_one("[solver]\nsafety_factor = 2.5\n",
             {kFile + ": solver.safety_factor = 2.5: must be in (0, 2]"});
}
TEST(CaseFileBad, DtNegative) {
  expect_one("[solver]\ndt_s = -1e-9\n", {kFile + ": solver.dt_s = -1e-9: must be >= 0 (s"});
}
TEST(CaseFileBad, SampleEveryZero) {
  expect_one("[output]\nsample_every = 0\n",
             {kFile + ": output.sample_every = 0: must be an integer >= 1"});
}
TEST(CaseFileBad, PlatenVelocityZero) {
  expect_one("[loading]\nplaten_velocity_m_s = 0\n",
             {kFile + ": loading.platen_velocity_m_s = 0: must be in (0, 10] (m/s)"});
}
TEST(CaseFileBad, PostPeakFractionOne) {
  expect_one("[stop]\npost_peak_fraction = 1\n",
             {kFile + ": stop.post_peak_fraction = 1: must be in [0, 1)"});
}
TEST(CaseFileBad, StrainZero) {
  expect_one("[stop]\nstrain = 0\n", {kFile + ": stop.strain = 0: must be in (0, 1)"});
}
TEST(CaseFileBad, StepsZero) {
  expect_one("[stop]\nsteps = 0\n", {kFile + ": stop.steps = 0: must be an integer >= 1"});
}

// ---- enumerations ----

TEST(CaseFileBad, TestKind) {
  expect_one("[loading]\ntest = \"shear\"\n",
             {kFile + ": loading.test = \"shear\": must be one of \"uniaxial_compression\", "
                      "\"direct_tension\""});
}
TEST(CaseFileBad, Element) {
  expect_one("[mesh]\nelement = \"hexagon\"\n",
             {kFile + ": mesh.element = \"hexagon\": must be one of \"triangle\", \"quad\""});
}
TEST(CaseFileBad, Platens) {
  expect_one("[loading]\nplatens = \"sticky\"\n",
             {kFile + ": loading.platens = \"sticky\": must be one of \"rough\", \"smooth\""});
}
TEST(CaseFileBad, Precision) {
  expect_one("[solver]\nprecision = \"half\"\n",
             {kFile + ": solver.precision = \"half\": must be one of \"double\", \"float\""});
}

// ---- files ----

TEST(CaseFileBad, MissingMeshFile) {
  expect_one("[mesh]\nfile = \"nope.msh\"\n",
             {kFile + ": mesh.file = \"nope.msh\": must be an existing gmsh .msh file",
              "not found: " + (temp_dir() / "nope.msh").string()});
}
TEST(CaseFileBad, TomlSyntaxError) {
  expect_one("[mesh]\nsize_mm = = 2\n", {kFile + ":2:", ": TOML syntax error: "});
}
TEST(CaseFileBad, UnreadableCaseFile) {
  const std::string path = (temp_dir() / "no_such_case.toml").string();
  try {
    gbdvib::load_case(path);
    FAIL() << "no CaseError";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.lines.size(), 1u) << e.what();
    EXPECT_EQ(e.lines[0], path + ": cannot read the case file: No such file or directory");
  }
}

// ---- --set ----

TEST(CaseFileBad, MalformedSetNoEquals) {
  expect_one("", {"--set mesh.size_mm: malformed override; expected section.key=value"},
             {"mesh.size_mm"});
}
TEST(CaseFileBad, MalformedSetNoSection) {
  expect_one("", {"--set size_mm=0.25: malformed override"}, {"size_mm=0.25"});
}
TEST(CaseFileBad, SetUnknownKey) {
  expect_one("", {"--set mesh.elemnt=quad: mesh.elemnt: unknown key; allowed in [mesh]: size_mm"},
             {"mesh.elemnt=quad"});
}
TEST(CaseFileBad, SetUnknownSection) {
  expect_one("", {"--set meshes.size_mm=1: meshes: unknown section; allowed sections: case"},
             {"meshes.size_mm=1"});
}
TEST(CaseFileBad, SetBadValue) {
  expect_one("[material]\nmu = 0.2\n",
             {"--set material.mu=0.7: material.mu = 0.7: must be in (-1, 0.5)"},
             {"material.mu=0.7"});
}

// ---- grain cases, grain boundary, includes: one row per kind of bad input ----

namespace {

// A [[minerals]] entry with every key; `change` gives a key another value text ("" drops it;
// a key not in the entry is added).
std::string mineral(const std::string& name, const std::string& fraction,
                    const std::vector<std::pair<std::string, std::string>>& change = {}) {
  std::vector<std::pair<std::string, std::string>> keys = {
      {"name", "\"" + name + "\""}, {"E_GPa", "8.45"},   {"mu", "0.2"},
      {"density_kg_m3", "2600"},    {"eps_r", "3.6e-3"}, {"eps_theta", "3.06e-3"},
      {"fraction", fraction}};
  for (const auto& [k, v] : change) {
    auto it = std::find_if(keys.begin(), keys.end(), [&](const auto& kv) { return kv.first == k; });
    if (it == keys.end()) keys.emplace_back(k, v);
    else it->second = v;
  }
  std::string s = "[[minerals]]\n";
  for (const auto& [k, v] : keys)
    if (!v.empty()) s += k + " = " + v + "\n";
  return s;
}

// Two minerals, the second one changed.
std::string two(const std::vector<std::pair<std::string, std::string>>& change = {}) {
  return mineral("quartz", "0.4") + mineral("feldspar", "0.6", change);
}

std::string in_temp(const std::string& name) { return (temp_dir() / name).string(); }

struct Bad {
  std::string name, text;
  std::vector<std::string> parts, sets = {};
  std::vector<std::pair<std::string, std::string>> files = {};  // written to temp_dir() first
};

std::vector<Bad> bad_rows() {
  const std::string f = kFile + ": ";
  const std::string missing = ": missing: required in every [[minerals]] entry; must be ";
  std::vector<Bad> rows = {
      // [[minerals]]: shape, count, names
      {"MineralsNotAnArray", "minerals = 3\n", {f + "minerals = 3: must be an array of tables"}},
      {"MineralsAsATable", "[minerals]\nname = \"q\"\n",
       {f + "minerals = [minerals]: must be an array of tables ([[minerals]] entries)"}},
      {"MineralEntryNotATable", "minerals = [1]\n",
       {f + "minerals[1] = 1: must be a table (a [[minerals]] entry)"}},
      {"NoMinerals", "minerals = []\n", {f + "minerals = 0 entries: must hold 1 to 255 entries"}},
      {"MineralUnknownKey", two({{"E_Gpa", "1"}}),
       {f + "minerals[2].E_Gpa: unknown key; allowed in [[minerals]]: name, E_GPa, mu, "
            "density_kg_m3, eps_r, eps_theta, fraction"}},
      {"MineralNameMissing", two({{"name", ""}}),
       {f + "minerals[2].name" + missing + "a string"}},
      {"MineralEMissing", two({{"E_GPa", ""}}), {f + "minerals[2].E_GPa" + missing + "> 0 (GPa)"}},
      {"MineralMuMissing", two({{"mu", ""}}), {f + "minerals[2].mu" + missing + "in (-1, 0.5)"}},
      {"MineralDensityMissing", two({{"density_kg_m3", ""}}),
       {f + "minerals[2].density_kg_m3" + missing + "> 0 (kg/m^3)"}},
      {"MineralEpsRMissing", two({{"eps_r", ""}}),
       {f + "minerals[2].eps_r" + missing + "in (0, 1)"}},
      {"MineralEpsThetaMissing", two({{"eps_theta", ""}}),
       {f + "minerals[2].eps_theta" + missing + "in (0, 1) (rad)"}},
      {"MineralFractionMissing", two({{"fraction", ""}}),
       {f + "minerals[2].fraction" + missing + "in (0, 1]"}},
      {"MineralNameNotString", two({{"name", "5"}}),
       {f + "minerals[2].name = 5: must be a string"}},
      {"MineralNameWithDot", mineral("quartz", "0.4") + mineral("feld.spar", "0.6"),
       {f + "minerals[2].name = \"feld.spar\": must match [A-Za-z0-9_-]+"}},
      {"MineralNameEmpty", mineral("quartz", "0.4") + mineral("", "0.6"),
       {f + "minerals[2].name = \"\": must match [A-Za-z0-9_-]+"}},
      {"MineralNameDuplicate", mineral("quartz", "0.4") + mineral("quartz", "0.6"),
       {f + "minerals[2].name = \"quartz\": must be unique; minerals[1] has the same name"}},
      // [[minerals]]: values
      {"MineralStringForNumber", two({{"E_GPa", "\"hard\""}}),
       {f + "minerals[2].E_GPa = \"hard\": must be a number (GPa)"}},
      {"MineralEZero", two({{"E_GPa", "0"}}), {f + "minerals[2].E_GPa = 0: must be > 0 (GPa)"}},
      {"MineralMuHalf", two({{"mu", "0.5"}}), {f + "minerals[2].mu = 0.5: must be in (-1, 0.5)"}},
      {"MineralMuMinusOne", two({{"mu", "-1"}}), {f + "minerals[2].mu = -1: must be in (-1, 0.5)"}},
      {"MineralDensityZero", two({{"density_kg_m3", "0"}}),
       {f + "minerals[2].density_kg_m3 = 0: must be > 0 (kg/m^3)"}},
      {"MineralEpsRZero", two({{"eps_r", "0"}}), {f + "minerals[2].eps_r = 0: must be in (0, 1)"}},
      {"MineralEpsROne", two({{"eps_r", "1"}}), {f + "minerals[2].eps_r = 1: must be in (0, 1)"}},
      {"MineralEpsThetaZero", two({{"eps_theta", "0.0"}}),
       {f + "minerals[2].eps_theta = 0.0: must be in (0, 1) (rad)"}},
      {"MineralEpsThetaOne", two({{"eps_theta", "1"}}),
       {f + "minerals[2].eps_theta = 1: must be in (0, 1) (rad)"}},
      {"MineralFractionZero", two({{"fraction", "0"}}),
       {f + "minerals[2].fraction = 0: must be in (0, 1]"}},
      {"MineralFractionAboveOne", two({{"fraction", "1.5"}}),
       {f + "minerals[2].fraction = 1.5: must be in (0, 1]"}},
      {"FractionSum", two({{"fraction", "0.5"}}),
       {f + "minerals.fraction = 0.9 (the sum over the [[minerals]] entries): the fractions "
            "must sum to 1 (within 1e-6)"}},
      {"FractionSumJustOff", two({{"fraction", "0.600002"}}), {f + "minerals.fraction = 1.000002"}},
      {"MaterialAndMinerals", "[material]\nE_GPa = 8\n" + two(),
       {f + "material: not allowed together with [[minerals]] (from " + kFile +
        "); drop [material]"}},
      // [grains]
      {"GrainsWithoutMinerals", "[grains]\nseed = 2\n",
       {f + "grains: allowed only in a grain case, with [[minerals]]; drop [grains], or add "
            "[[minerals]]"}},
      {"GrainsNotATable", "grains = 1\n" + two(), {f + "grains = 1: must be a table ([grains])"}},
      {"GrainsUnknownKey", two() + "[grains]\nsize_mm = 2\n",
       {f + "grains.size_mm: unknown key; allowed in [grains]: mean_size_mm, seed, "
            "heterogeneity, aspect, direction"}},
      {"MeanSizeZero", two() + "[grains]\nmean_size_mm = 0\n",
       {f + "grains.mean_size_mm = 0: must be > 0 (mm)"}},
      {"MeanSizeHalfTheThickness", two() + "[grains]\nmean_size_mm = 25\n",
       {f + "grains.mean_size_mm = 25: must be > 0 and < min(height_mm, thickness_mm)/2 = 25 "
            "(mm)"}},
      {"SeedNegative", two() + "[grains]\nseed = -1\n",
       {f + "grains.seed = -1: must be an integer in [0, 4294967295]"}},
      {"SeedTwoTo32", two() + "[grains]\nseed = 4294967296\n",
       {f + "grains.seed = 4294967296: must be an integer in [0, 4294967295]"}},
      {"SeedFloat", two() + "[grains]\nseed = 1.5\n",
       {f + "grains.seed = 1.5: must be an integer in [0, 4294967295]"}},
      {"HeterogeneityNegative", two() + "[grains]\nheterogeneity = -0.1\n",
       {f + "grains.heterogeneity = -0.1: must be in [0, 1]"}},
      {"HeterogeneityAboveOne", two() + "[grains]\nheterogeneity = 1.1\n",
       {f + "grains.heterogeneity = 1.1: must be in [0, 1]"}},
      {"AspectBelowOne", two() + "[grains]\naspect = 0.5\n",
       {f + "grains.aspect = 0.5: must be in [1, 10] (long/short axis)"}},
      {"AspectAboveTen", two() + "[grains]\naspect = 10.5\n",
       {f + "grains.aspect = 10.5: must be in [1, 10]"}},
      {"DirectionName", two() + "[grains]\ndirection = \"diagonal\"\n",
       {f + "grains.direction = \"diagonal\": must be \"vertical\", \"horizontal\" or a number "
            "of degrees in [0, 180)"}},
      {"Direction180", two() + "[grains]\ndirection = 180\n",
       {f + "grains.direction = 180: must be \"vertical\""}},
      {"DirectionNegative", two() + "[grains]\ndirection = -10.0\n",
       {f + "grains.direction = -10.0: must be \"vertical\""}},
      {"DirectionBool", two() + "[grains]\ndirection = true\n",
       {f + "grains.direction = true: must be \"vertical\""}},
      // [grain_boundary] (in a homogeneous case: its crack-face keys act there too)
      {"GrainBoundaryNotATable", "grain_boundary = 1\n",
       {f + "grain_boundary = 1: must be a table ([grain_boundary])"}},
      {"GrainBoundaryUnknownKey", "[grain_boundary]\nkn = 1\n",
       {f + "grain_boundary.kn: unknown key; allowed in [grain_boundary]: E_GPa, mu, "
            "tensile_strength_MPa, cohesion_MPa, friction_deg, kn_MPa_per_mm, ks_kPa_per_mm, "
            "normal_contact"}},
      {"GrainBoundaryEZero", "[grain_boundary]\nE_GPa = 0\n",
       {f + "grain_boundary.E_GPa = 0: must be > 0 (GPa)"}},
      {"GrainBoundaryMuHalf", "[grain_boundary]\nmu = 0.5\n",
       {f + "grain_boundary.mu = 0.5: must be in (-1, 0.5), or \"mean\" (the mean of the two "
            "minerals' mu)"}},
      {"GrainBoundaryMuMinusOne", "[grain_boundary]\nmu = -1\n",
       {f + "grain_boundary.mu = -1: must be in (-1, 0.5), or \"mean\""}},
      {"GrainBoundaryMuName", "[grain_boundary]\nmu = \"median\"\n",
       {f + "grain_boundary.mu = \"median\": must be in (-1, 0.5)"}},
      {"TensileStrengthZero", "[grain_boundary]\ntensile_strength_MPa = 0\n",
       {f + "grain_boundary.tensile_strength_MPa = 0: must be > 0 (MPa)"}},
      {"CohesionNegative", "[grain_boundary]\ncohesion_MPa = -45\n",
       {f + "grain_boundary.cohesion_MPa = -45: must be > 0 (MPa)"}},
      {"FrictionNegative", "[grain_boundary]\nfriction_deg = -1\n",
       {f + "grain_boundary.friction_deg = -1: must be in [0, 89] (degrees)"}},
      {"Friction90", "[grain_boundary]\nfriction_deg = 90\n",
       {f + "grain_boundary.friction_deg = 90: must be in [0, 89] (degrees)"}},
      {"KnZero", "[grain_boundary]\nkn_MPa_per_mm = 0\n",
       {f + "grain_boundary.kn_MPa_per_mm = 0: must be > 0 (MPa/mm)"}},
      {"KsZero", "[grain_boundary]\nks_kPa_per_mm = 0\n",
       {f + "grain_boundary.ks_kPa_per_mm = 0: must be > 0 (kPa/mm)"}},
      {"NormalContact", "[grain_boundary]\nnormal_contact = \"glue\"\n",
       {f + "grain_boundary.normal_contact = \"glue\": must be one of \"bond\", \"joint\""}},
      // include
      {"IncludeMissing", "include = \"nope.toml\"\n",
       {f + "include = \"nope.toml\": must name a readable case file (relative to this file's "
            "folder); cannot read " + in_temp("nope.toml") + ": No such file or directory"}},
      {"IncludeNotString", "include = 3\n", {f + "include = 3: must be a string"}},
      {"IncludeInASection", "[case]\ninclude = \"a.toml\"\n",
       {f + "case.include: unknown key; allowed in [case]: name"}},
      {"IncludeSelf", "include = \"x.toml\"\n",
       {f + "include = \"x.toml\": an include cycle: " + kFile + " -> " + in_temp("x.toml")}},
      {"IncludeCycle", "include = \"cyc_a.toml\"\n",
       {in_temp("cyc_b.toml") + ": include = \"cyc_a.toml\": an include cycle: " + kFile +
        " -> " + in_temp("cyc_a.toml") + " -> " + in_temp("cyc_b.toml") + " -> " +
        in_temp("cyc_a.toml")},
       {},
       {{"cyc_a.toml", "include = \"cyc_b.toml\"\n"},
        {"cyc_b.toml", "include = \"cyc_a.toml\"\n"}}},
      {"IncludeTooDeep", "include = \"deep1.toml\"\n",
       {in_temp("deep4.toml") + ": include = \"deep5.toml\": includes nest at most 4 deep: " +
        kFile + " -> " + in_temp("deep1.toml") + " -> "},
       {},
       {{"deep1.toml", "include = \"deep2.toml\"\n"}, {"deep2.toml", "include = \"deep3.toml\"\n"},
        {"deep3.toml", "include = \"deep4.toml\"\n"}, {"deep4.toml", "include = \"deep5.toml\"\n"},
        {"deep5.toml", "[mesh]\nsize_mm = 1\n"}}},
      {"IncludedValueNamesTheIncludedFile", "include = \"inc_value.toml\"\n",
       {in_temp("inc_value.toml") + ": mesh.size_mm = 0: must be > 0 (mm)"},
       {},
       {{"inc_value.toml", "[mesh]\nsize_mm = 0\n"}}},
      {"IncludedMineralNamesTheIncludedFile",
       "include = \"inc_mineral.toml\"\n[mesh]\nsize_mm = 1\n",
       {in_temp("inc_mineral.toml") + ": minerals[2].E_GPa = 0: must be > 0 (GPa)"},
       {},
       {{"inc_mineral.toml", two({{"E_GPa", "0"}})}}},
      {"IncludedUnknownKey", "include = \"inc_key.toml\"\n",
       {in_temp("inc_key.toml") + ": mesh.elemnt: unknown key"},
       {},
       {{"inc_key.toml", "[mesh]\nelemnt = \"quad\"\n"}}},
      {"IncludedSyntaxError", "include = \"inc_syntax.toml\"\n",
       {in_temp("inc_syntax.toml") + ":2:", ": TOML syntax error: "},
       {},
       {{"inc_syntax.toml", "[mesh]\nsize_mm = = 1\n"}}},
      {"IncludedMaterialWithMinerals", "include = \"inc_material.toml\"\n" + two(),
       {in_temp("inc_material.toml") + ": material: not allowed together with [[minerals]] (from " +
        kFile + ")"},
       {},
       {{"inc_material.toml", "[material]\nmu = 0.25\n"}}},
      // --set on the new keys
      {"SetUnknownMineral", two(),
       {"--set minerals.biotite.E_GPa=7: minerals.biotite: no [[minerals]] entry is named "
        "\"biotite\"; the names are: quartz, feldspar"},
       {"minerals.biotite.E_GPa=7"}},
      {"SetMineralWithoutName", two(),
       {"--set minerals.E_GPa=21: minerals.E_GPa: a [[minerals]] key is set through its entry's "
        "name: minerals.<name>.<key>=value"},
       {"minerals.E_GPa=21"}},
      {"SetMineralUnknownKey", two(),
       {"--set minerals.quartz.E=21: minerals.quartz.E: unknown key; allowed in [[minerals]]"},
       {"minerals.quartz.E=21"}},
      {"SetMineralBadValue", two(),
       {"--set minerals.quartz.mu=0.5: minerals[1].mu = 0.5: must be in (-1, 0.5)"},
       {"minerals.quartz.mu=0.5"}},
      {"SetMineralInAHomogeneousCase", "",
       {"--set minerals.quartz.E_GPa=21: minerals.quartz: no [[minerals]] entry is named "
        "\"quartz\"; this case has no [[minerals]] entries"},
       {"minerals.quartz.E_GPa=21"}},
      {"SetFractionBreaksTheSum", two(),
       {"--set minerals.quartz.fraction=0.1, " + f + "minerals.fraction = 0.7"},
       {"minerals.quartz.fraction=0.1"}},
      {"SetMaterialInAGrainCase", two(),
       {"--set material.E_GPa=9: material: not allowed together with [[minerals]]"},
       {"material.E_GPa=9"}},
      {"SetGrainsInAHomogeneousCase", "",
       {"--set grains.seed=2: grains: allowed only in a grain case"},
       {"grains.seed=2"}},
      {"SetGrainsBadValue", two(),
       {"--set grains.mean_size_mm=0: grains.mean_size_mm = 0: must be > 0 (mm)"},
       {"grains.mean_size_mm=0"}},
      {"SetGrainBoundaryBadValue", "",
       {"--set grain_boundary.friction_deg=95: grain_boundary.friction_deg = 95: must be in "
        "[0, 89]"},
       {"grain_boundary.friction_deg=95"}},
  };
  std::string many;  // 256 minerals of 1/256 each (exact): the sum is 1
  for (int i = 0; i < 256; ++i) many += mineral("m" + std::to_string(i), "0.00390625");
  rows.push_back(
      {"TooManyMinerals", many, {f + "minerals = 256 entries: must hold 1 to 255 entries"}});
  return rows;
}

void PrintTo(const Bad& b, std::ostream* os) { *os << b.name; }

class CaseFileBadRow : public ::testing::TestWithParam<Bad> {};

TEST_P(CaseFileBadRow, GivesOneLine) {
  const Bad& b = GetParam();
  for (const auto& [name, text] : b.files) std::ofstream(temp_dir() / name) << text;
  expect_one(b.text, b.parts, b.sets);
}

INSTANTIATE_TEST_SUITE_P(Grains, CaseFileBadRow, ::testing::ValuesIn(bad_rows()),
                         [](const ::testing::TestParamInfo<Bad>& i) { return i.param.name; });

}  // namespace

// ---- good paths ----

TEST(CaseFile, SeveralProblemsGiveOneLineEach) {
  const auto lines = errors_of(
      "[mesh]\nelemnt = \"quad\"\n[material]\nmu = 0.7\n[stop]\nsteps = 0\n[output]\n"
      "progress = \"yes\"\n",
      {"solver.safety_factor=3", "oops"});
  ASSERT_EQ(lines.size(), 6u) << ::testing::PrintToString(lines);
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  for (const char* p : {"mesh.elemnt: unknown key", "material.mu = 0.7", "stop.steps = 0",
                        "output.progress = \"yes\"", "--set solver.safety_factor=3: solver",
                        "--set oops: malformed"})
    EXPECT_NE(all.find(p), std::string::npos) << p;
}

TEST(CaseFile, DefaultsAreTheCaseSpecDefaultsInSI) {
  const CaseSpec c = parse("");
  const CaseSpec d;
  EXPECT_EQ(c.source_file, kFile);
  EXPECT_EQ(c.name, "x");  // the file's stem
  EXPECT_DOUBLE_EQ(c.height, d.height);
  EXPECT_DOUBLE_EQ(c.thickness, d.thickness);
  EXPECT_DOUBLE_EQ(c.mesh_size, d.mesh_size);
  EXPECT_EQ(c.shape, d.shape);
  EXPECT_EQ(c.mesh_file, "");
  EXPECT_DOUBLE_EQ(c.mesh_file_unit, d.mesh_file_unit);
  EXPECT_EQ(c.material.name, d.material.name);
  EXPECT_DOUBLE_EQ(c.material.E, d.material.E);
  EXPECT_DOUBLE_EQ(c.material.mu, d.material.mu);
  EXPECT_DOUBLE_EQ(c.material.rho, d.material.rho);
  EXPECT_DOUBLE_EQ(c.material.eps_r, d.material.eps_r);
  EXPECT_DOUBLE_EQ(c.material.eps_theta, d.material.eps_theta);
  EXPECT_EQ(c.test, d.test);
  EXPECT_DOUBLE_EQ(c.platen_velocity, d.platen_velocity);
  EXPECT_DOUBLE_EQ(c.ramp_time, d.ramp_time);
  EXPECT_EQ(c.platens, d.platens);
  EXPECT_DOUBLE_EQ(c.damping, d.damping);
  EXPECT_DOUBLE_EQ(c.stop_post_peak_fraction, d.stop_post_peak_fraction);
  EXPECT_DOUBLE_EQ(c.stop_strain, d.stop_strain);
  EXPECT_DOUBLE_EQ(c.stop_time, d.stop_time);
  EXPECT_EQ(c.stop_steps, d.stop_steps);
  EXPECT_DOUBLE_EQ(c.safety_factor, d.safety_factor);
  EXPECT_DOUBLE_EQ(c.dt, d.dt);
  EXPECT_EQ(c.precision, d.precision);
  EXPECT_EQ(c.sample_every, d.sample_every);
  EXPECT_EQ(c.progress, d.progress);
  EXPECT_FALSE(c.has_grains());
  EXPECT_TRUE(c.mineral_fractions.empty());
  expect_grain_boundary(c.grain_boundary, d.grain_boundary);
}

TEST(CaseFile, ResolvedHasEveryKey) {
  const CaseSpec c = parse("");
  const toml::table t = toml::parse(c.resolved_toml);
  std::size_t n = 0;
  for (auto&& [section, keys] : t) n += keys.as_table()->size();
  EXPECT_EQ(n, 35u) << c.resolved_toml;  // [grain_boundary] too; no [grains] (homogeneous)
  EXPECT_FALSE(t.contains("grains"));
  EXPECT_FALSE(t.contains("minerals"));
  EXPECT_EQ(t["grain_boundary"]["mu"].value<std::string>(), "mean");
  EXPECT_EQ(t["mesh"]["size_mm"].value<double>(), 2.0);
  EXPECT_EQ(t["stop"]["steps"].value<long long>(), 100000000);
  EXPECT_NE(c.resolved_json.find("\"E_GPa\": 8.45"), std::string::npos) << c.resolved_json;
  EXPECT_NE(c.resolved_json.find("\"progress\": true"), std::string::npos) << c.resolved_json;
}

TEST(CaseFile, UnitConversion) {
  const CaseSpec c = parse("[mesh]\nsize_mm = 0.25\n[material]\nE_GPa = 8.45\n[geometry]\n"
                           "height_mm = 100\nthickness_mm = 50\n");  // integers where floats go
  EXPECT_DOUBLE_EQ(c.mesh_size, 2.5e-4);
  EXPECT_DOUBLE_EQ(c.material.E, 8.45e9);
  EXPECT_DOUBLE_EQ(c.height, 0.1);
  EXPECT_DOUBLE_EQ(c.thickness, 0.05);
}

TEST(CaseFile, OverridesWinOverTheFile) {
  const CaseSpec c = parse("[mesh]\nsize_mm = 2.0\n[loading]\ntest = \"uniaxial_compression\"\n",
                           {"mesh.size_mm=0.25", "loading.test=direct_tension",
                            "solver.precision = \"float\"", "output.progress=false",
                            "case.name=run-2"});
  EXPECT_DOUBLE_EQ(c.mesh_size, 2.5e-4);
  EXPECT_EQ(c.test, gbdvib::TestKind::direct_tension);
  EXPECT_EQ(c.precision, gbdvib::Precision::f32);
  EXPECT_FALSE(c.progress);
  EXPECT_EQ(c.name, "run-2");
  EXPECT_NE(c.resolved_toml.find("size_mm = 0.25\n"), std::string::npos) << c.resolved_toml;
}

static void expect_same(const CaseSpec& a, const CaseSpec& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.thickness, b.thickness);
  EXPECT_EQ(a.mesh_size, b.mesh_size);
  EXPECT_EQ(a.shape, b.shape);
  EXPECT_EQ(a.mesh_file, b.mesh_file);
  EXPECT_EQ(a.mesh_file_unit, b.mesh_file_unit);
  expect_material(a.material, b.material, true);
  ASSERT_EQ(a.minerals.size(), b.minerals.size());
  for (std::size_t i = 0; i < a.minerals.size(); ++i)
    expect_material(a.minerals[i], b.minerals[i], true);
  EXPECT_EQ(a.mineral_fractions, b.mineral_fractions);
  EXPECT_EQ(a.grains.mean_size, b.grains.mean_size);
  EXPECT_EQ(a.grains.seed, b.grains.seed);
  EXPECT_EQ(a.grains.heterogeneity, b.grains.heterogeneity);
  EXPECT_EQ(a.grains.aspect, b.grains.aspect);
  EXPECT_EQ(a.grains.direction_deg, b.grains.direction_deg);
  expect_grain_boundary(a.grain_boundary, b.grain_boundary, true);
  EXPECT_EQ(a.test, b.test);
  EXPECT_EQ(a.platen_velocity, b.platen_velocity);
  EXPECT_EQ(a.ramp_time, b.ramp_time);
  EXPECT_EQ(a.platens, b.platens);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.stop_post_peak_fraction, b.stop_post_peak_fraction);
  EXPECT_EQ(a.stop_strain, b.stop_strain);
  EXPECT_EQ(a.stop_time, b.stop_time);
  EXPECT_EQ(a.stop_steps, b.stop_steps);
  EXPECT_EQ(a.safety_factor, b.safety_factor);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.precision, b.precision);
  EXPECT_EQ(a.sample_every, b.sample_every);
  EXPECT_EQ(a.progress, b.progress);
  EXPECT_EQ(a.resolved_toml, b.resolved_toml);
  EXPECT_EQ(a.resolved_json, b.resolved_json);
}

TEST(CaseFile, ResolvedTomlRoundTrips) {
  std::ofstream(temp_dir() / "quads.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const CaseSpec a = parse(
      "[case]\nname = \"rt\"\n[geometry]\nheight_mm = 80\nthickness_mm = 40.5\n"
      "[mesh]\nsize_mm = 0.3\nelement = \"quad\"\nfile = \"quads.msh\"\nfile_unit_m = 1\n"
      "[material]\nname = \"biotite \\\"dark\\\"\"\nE_GPa = 1e-1\nmu = 0.3\neps_theta = 0.1\n"
      "[loading]\ntest = \"direct_tension\"\nplatens = \"smooth\"\nramp_time_s = 1e-4\n"
      "[stop]\nsteps = 12345\n[solver]\ndt_s = 3.3e-9\nprecision = \"float\"\n"
      "[output]\nprogress = false\nsample_every = 7\n");
  EXPECT_EQ(a.mesh_file, (temp_dir() / "quads.msh").string());
  EXPECT_NO_THROW((void)toml::parse(a.resolved_toml)) << a.resolved_toml;
  // Read back from another folder: the mesh path was resolved to an absolute one.
  expect_same(a, parse_case(a.resolved_toml, kFile, {}, "/"));
}

TEST(CaseFile, ShippedCasesLoad) {
  const std::string dir = std::string(GBDVIB_SOURCE_DIR) + "/cases/";
  const CaseSpec u = gbdvib::load_case(dir + "ucs_homogeneous.toml");
  EXPECT_EQ(u.name, "ucs_homogeneous");
  EXPECT_EQ(u.test, gbdvib::TestKind::uniaxial_compression);
  EXPECT_DOUBLE_EQ(u.stop_post_peak_fraction, 0.5);
  EXPECT_DOUBLE_EQ(u.stop_strain, 0.02);
  EXPECT_DOUBLE_EQ(u.mesh_size, 2e-3);
  const CaseSpec t = gbdvib::load_case(dir + "tension_homogeneous.toml");
  EXPECT_EQ(t.name, "tension_homogeneous");
  EXPECT_EQ(t.test, gbdvib::TestKind::direct_tension);
  EXPECT_DOUBLE_EQ(t.stop_post_peak_fraction, 0.3);
  EXPECT_DOUBLE_EQ(t.stop_strain, 0.005);
  // The paper's resolution, as the case file's comment says.
  EXPECT_DOUBLE_EQ(gbdvib::load_case(dir + "ucs_homogeneous.toml", {"mesh.size_mm=0.25"}).mesh_size,
                   2.5e-4);
}

// ---- grain cases: good paths ----

TEST(CaseFile, GraniteCasesHaveThePapersValuesInSI) {
  const std::string dir = std::string(GBDVIB_SOURCE_DIR) + "/cases/";
  for (const char* file : {"ucs_granite.toml", "tension_granite.toml"}) {
    SCOPED_TRACE(file);
    const CaseSpec c = gbdvib::load_case(dir + file);
    ASSERT_TRUE(c.has_grains());
    ASSERT_EQ(c.minerals.size(), 3u);
    expect_material(c.minerals[0], {"quartz", 20.26e9, 0.15, 2650.0, 2.4e-3, 1.92e-3});
    expect_material(c.minerals[1], {"feldspar", 8.45e9, 0.2, 2600.0, 3.6e-3, 3.06e-3});
    expect_material(c.minerals[2], {"biotite", 7.11e9, 0.3, 2600.0, 4.1e-3, 3.28e-3});
    ASSERT_EQ(c.mineral_fractions.size(), 3u);
    EXPECT_DOUBLE_EQ(c.mineral_fractions[0], 0.30);
    EXPECT_DOUBLE_EQ(c.mineral_fractions[1], 0.45);
    EXPECT_DOUBLE_EQ(c.mineral_fractions[2], 0.25);
    EXPECT_DOUBLE_EQ(c.grains.mean_size, 2.23e-3);
    EXPECT_DOUBLE_EQ(c.grains.heterogeneity, 1.0);
    EXPECT_DOUBLE_EQ(c.grains.aspect, 1.0);
    EXPECT_DOUBLE_EQ(c.grains.direction_deg, 90.0);
    // The paper's E_gb, σ̄_n, c, φ, k_n = 10 MPa/mm, k_s = 1 kPa/mm; μ_gb the minerals' mean.
    expect_grain_boundary(c.grain_boundary, {7.11e9, -1, 39.75e6, 45e6, 28, 1e10, 1e6,
                                             gbdvib::NormalContact::bond});
    EXPECT_DOUBLE_EQ(c.height, 0.1);
    EXPECT_DOUBLE_EQ(c.thickness, 0.05);
    EXPECT_DOUBLE_EQ(c.mesh_size, 5e-4);
    EXPECT_DOUBLE_EQ(c.platen_velocity, 0.05);
    EXPECT_DOUBLE_EQ(c.damping, 0.7);
    EXPECT_EQ(c.platens, gbdvib::Platens::rough);
    EXPECT_EQ(c.resolved_toml.find("include"), std::string::npos) << c.resolved_toml;
    EXPECT_EQ(c.resolved_toml.find("[material]"), std::string::npos) << c.resolved_toml;
  }
  const CaseSpec u = gbdvib::load_case(dir + "ucs_granite.toml");
  EXPECT_EQ(u.name, "ucs_granite");
  EXPECT_EQ(u.test, gbdvib::TestKind::uniaxial_compression);
  EXPECT_DOUBLE_EQ(u.stop_post_peak_fraction, 0.5);
  EXPECT_DOUBLE_EQ(u.stop_strain, 0.02);
  const CaseSpec t = gbdvib::load_case(dir + "tension_granite.toml");
  EXPECT_EQ(t.name, "tension_granite");
  EXPECT_EQ(t.test, gbdvib::TestKind::direct_tension);
  EXPECT_DOUBLE_EQ(t.stop_post_peak_fraction, 0.3);
  EXPECT_DOUBLE_EQ(t.stop_strain, 0.005);
  // The paper's resolution, as the case files' comment says; granite.toml alone is a case too.
  EXPECT_DOUBLE_EQ(gbdvib::load_case(dir + "ucs_granite.toml", {"mesh.size_mm=0.25"}).mesh_size,
                   2.5e-4);
  EXPECT_EQ(gbdvib::load_case(dir + "granite.toml").minerals.size(), 3u);
}

TEST(CaseFile, GrainDefaultsAreTheCaseSpecDefaults) {
  const CaseSpec c = parse(mineral("quartz", "1"));
  const gbdvib::GrainSettings d;
  ASSERT_EQ(c.minerals.size(), 1u);
  expect_material(c.minerals[0], {"quartz", 8.45e9, 0.2, 2600.0, 3.6e-3, 3.06e-3});
  EXPECT_EQ(c.mineral_fractions, std::vector<double>{1.0});
  EXPECT_DOUBLE_EQ(c.grains.mean_size, d.mean_size);
  EXPECT_EQ(c.grains.seed, d.seed);
  EXPECT_DOUBLE_EQ(c.grains.heterogeneity, d.heterogeneity);
  EXPECT_DOUBLE_EQ(c.grains.aspect, d.aspect);
  EXPECT_DOUBLE_EQ(c.grains.direction_deg, d.direction_deg);
  expect_grain_boundary(c.grain_boundary, gbdvib::GrainBoundary{});
  EXPECT_NE(c.resolved_toml.find("[grains]\nmean_size_mm = 2.23\nseed = 1\n"), std::string::npos)
      << c.resolved_toml;
}

TEST(CaseFile, GrainAndBoundaryUnits) {
  const std::string text = two() +
                           "[grains]\nmean_size_mm = 3\nseed = 4294967295\ndirection = 30\n"
                           "[grain_boundary]\nE_GPa = 5\nmu = 0.25\ntensile_strength_MPa = 12.5\n"
                           "cohesion_MPa = 40\nkn_MPa_per_mm = 20\nks_kPa_per_mm = 3\n"
                           "normal_contact = \"joint\"\n";
  const CaseSpec c = parse(text, {"minerals.feldspar.fraction=0.6000005"});  // sum within 1e-6
  EXPECT_DOUBLE_EQ(c.grains.mean_size, 3e-3);
  EXPECT_EQ(c.grains.seed, 4294967295u);
  EXPECT_DOUBLE_EQ(c.grains.direction_deg, 30.0);
  EXPECT_DOUBLE_EQ(c.grain_boundary.E, 5e9);
  EXPECT_DOUBLE_EQ(c.grain_boundary.mu, 0.25);
  EXPECT_DOUBLE_EQ(c.grain_boundary.tensile_strength, 12.5e6);
  EXPECT_DOUBLE_EQ(c.grain_boundary.cohesion, 40e6);
  EXPECT_DOUBLE_EQ(c.grain_boundary.k_n, 2e10);  // 20 MPa/mm in Pa/m
  EXPECT_DOUBLE_EQ(c.grain_boundary.k_s, 3e6);   // 3 kPa/mm in Pa/m
  EXPECT_EQ(c.grain_boundary.normal_contact, gbdvib::NormalContact::joint);
  EXPECT_NE(c.resolved_toml.find("direction = 30.0\n"), std::string::npos) << c.resolved_toml;
}

TEST(CaseFile, DirectionByNameOrDegrees) {
  for (const auto& [given, deg] : std::vector<std::pair<std::string, double>>{
           {"\"vertical\"", 90}, {"\"horizontal\"", 0}, {"0", 0}, {"179.5", 179.5}}) {
    const CaseSpec c = parse(two() + "[grains]\ndirection = " + given + "\n");
    EXPECT_DOUBLE_EQ(c.grains.direction_deg, deg) << given;
    EXPECT_NE(c.resolved_toml.find("direction = " + given), std::string::npos) << c.resolved_toml;
  }
}

TEST(CaseFile, IncludeMergesKeyByKeyAndReplacesMinerals) {
  std::ofstream(temp_dir() / "merge_base.toml")
      << "[case]\nname = \"base\"\n[mesh]\nsize_mm = 1\nelement = \"quad\"\n"
      << mineral("quartz", "0.4") << mineral("feldspar", "0.6")
      << "[grains]\nseed = 5\naspect = 2\n";
  const CaseSpec c =
      parse("include = \"merge_base.toml\"\n[mesh]\nsize_mm = 0.5\n[grains]\naspect = 3\n" +
            mineral("biotite", "1", {{"E_GPa", "7.11"}}));
  EXPECT_EQ(c.name, "base");                    // only in the included file
  EXPECT_DOUBLE_EQ(c.mesh_size, 5e-4);          // the including file wins
  EXPECT_EQ(c.shape, gbdvib::CellShape::quad);  // a key of the same section, kept
  EXPECT_EQ(c.grains.seed, 5u);
  EXPECT_DOUBLE_EQ(c.grains.aspect, 3.0);
  ASSERT_EQ(c.minerals.size(), 1u);  // the whole array replaced
  EXPECT_EQ(c.minerals[0].name, "biotite");
  EXPECT_DOUBLE_EQ(c.minerals[0].E, 7.11e9);
  EXPECT_EQ(c.mineral_fractions, std::vector<double>{1.0});
  // --set applies after the merge, over both files.
  EXPECT_DOUBLE_EQ(
      parse("include = \"merge_base.toml\"\n", {"mesh.size_mm=0.25", "grains.seed=9"}).mesh_size,
      2.5e-4);
}

TEST(CaseFile, IncludesNestFourDeepRelativeToEachFile) {
  const fs::path sub = temp_dir() / "nest";
  fs::create_directories(sub / "deeper");
  std::ofstream(sub / "n1.toml") << "include = \"deeper/n2.toml\"\n[stop]\nsteps = 11\n";
  std::ofstream(sub / "deeper" / "n2.toml")
      << "include = \"../n3.toml\"\n[stop]\nsteps = 22\nstrain = 0.01\n";
  std::ofstream(sub / "n3.toml") << "include = \"n4.toml\"\n[mesh]\nfile = \"n.msh\"\n";
  std::ofstream(sub / "n4.toml") << "[output]\nsample_every = 44\n[stop]\nsteps = 44\n";
  std::ofstream(sub / "n.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  const CaseSpec c = parse("include = \"nest/n1.toml\"\n");
  EXPECT_EQ(c.stop_steps, 11);
  EXPECT_DOUBLE_EQ(c.stop_strain, 0.01);
  EXPECT_EQ(c.sample_every, 44);
  EXPECT_EQ(c.mesh_file, (sub / "n.msh").string());  // relative to the file that names it
}

TEST(CaseFile, SetMineralByName) {
  const CaseSpec c = parse(two(), {"minerals.feldspar.E_GPa=21", "minerals.quartz.name=qz",
                                   "grains.mean_size_mm=3.0", "grain_boundary.cohesion_MPa=40"});
  EXPECT_DOUBLE_EQ(c.minerals[1].E, 21e9);
  EXPECT_DOUBLE_EQ(c.minerals[0].E, 8.45e9);
  EXPECT_EQ(c.minerals[0].name, "qz");
  EXPECT_DOUBLE_EQ(c.grains.mean_size, 3e-3);
  EXPECT_DOUBLE_EQ(c.grain_boundary.cohesion, 40e6);
  // On the shipped case, through the include.
  const std::string dir = std::string(GBDVIB_SOURCE_DIR) + "/cases/";
  const CaseSpec u = gbdvib::load_case(dir + "ucs_granite.toml", {"minerals.quartz.E_GPa=21"});
  EXPECT_DOUBLE_EQ(u.minerals[0].E, 21e9);
  EXPECT_DOUBLE_EQ(u.minerals[1].E, 8.45e9);
}

TEST(CaseFile, GrainCaseResolvedTomlRoundTrips) {
  std::ofstream(temp_dir() / "rt_granite.toml")
      << mineral("quartz", "0.3", {{"E_GPa", "20.26"}, {"mu", "0.15"}})
      << mineral("feldspar", "0.45") << mineral("bio-tite_2", "0.25", {{"mu", "0.3"}})
      << "[grains]\nmean_size_mm = 2.23\n";
  const CaseSpec a = parse(
      "include = \"rt_granite.toml\"\n[grains]\nseed = 17\nheterogeneity = 0.5\n"
      "aspect = 2.5\ndirection = \"horizontal\"\n[grain_boundary]\nmu = 0.1\n"
      "normal_contact = \"joint\"\n[mesh]\nsize_mm = 1\n",
      {"minerals.feldspar.eps_r=4e-3", "grain_boundary.ks_kPa_per_mm=2.5"});
  const toml::table t = toml::parse(a.resolved_toml);
  EXPECT_FALSE(t.contains("include"));
  EXPECT_FALSE(t.contains("material"));
  ASSERT_TRUE(t["minerals"].is_array_of_tables()) << a.resolved_toml;
  EXPECT_EQ(t["minerals"].as_array()->size(), 3u);
  EXPECT_EQ(t["minerals"][2]["name"].value<std::string>(), "bio-tite_2");
  EXPECT_EQ(t["minerals"][1]["eps_r"].value<double>(), 4e-3);
  EXPECT_EQ(t["grains"]["direction"].value<std::string>(), "horizontal");
  EXPECT_NE(a.resolved_json.find("\"minerals\": [\n    {\n      \"name\": \"quartz\","),
            std::string::npos)
      << a.resolved_json;
  EXPECT_NE(a.resolved_json.find("\n    },\n    {\n      \"name\": \"feldspar\","),
            std::string::npos);
  EXPECT_NE(a.resolved_json.find("\n    }\n  ],\n  \"grains\": {"), std::string::npos);
  expect_same(a, parse_case(a.resolved_toml, kFile, {}, "/"));
  // "mean" round-trips too.
  const CaseSpec m = parse(two());
  expect_same(m, parse_case(m.resolved_toml, kFile, {}, "/"));
}
