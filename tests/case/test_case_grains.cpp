// The case-file reader for grain cases: [[minerals]], [grains], [grain_boundary] and include,
// one test per kind of bad input (exactly one error line naming the file or --set, the key,
// the value and what is allowed), then the good paths.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <utility>
#include <vector>

#include "tests/support/case_test_util.hpp"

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

// deep1.toml includes deep2.toml … up to deep<n>.toml, which sets a key: a chain n files long
// below the case that includes deep1.toml.
std::vector<std::pair<std::string, std::string>> deep_chain(int n) {
  std::vector<std::pair<std::string, std::string>> files;
  for (int k = 1; k < n; ++k)
    files.push_back({"deep" + std::to_string(k) + ".toml", "include = \"deep" + std::to_string(k + 1) + ".toml\"\n"});
  files.push_back({"deep" + std::to_string(n) + ".toml", "[mesh]\nsize_mm = 1\n"});
  return files;
}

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
            "density_kg_m3, eps_r, eps_theta, angle_friction, angle_confinement, fraction"}},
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
      {"MineralAngleFrictionNegative", two({{"angle_friction", "-1"}}),
       {f + "minerals[2].angle_friction = -1: must be in [0, 100)"}},
      {"MineralAngleConfinementNegative", two({{"angle_confinement", "-0.5"}}),
       {f + "minerals[2].angle_confinement = -0.5: must be in [0, 100)"}},
      {"MineralAngleConfinementTooLarge", two({{"angle_confinement", "100"}}),
       {f + "minerals[2].angle_confinement = 100: must be in [0, 100)"}},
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
       {in_temp("deep16.toml") + ": include = \"deep17.toml\": includes nest at most 16 deep: " +
        kFile + " -> " + in_temp("deep1.toml") + " -> "},
       {},
       deep_chain(17)},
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
  write_rectangle_msh(sub / "n.msh", 50, 100);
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
