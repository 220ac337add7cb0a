// The warnings of a valid case (host/case/case_warnings.hpp): a platen velocity far above
// quasi-static, at the criterion's edge on either side, and an SFUT whose reference UCS was
// measured on another mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "host/case/case_file.hpp"
#include "host/case/case_warnings.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
using gbdvib::testing::TempDir;

namespace {

const std::string kCases = std::string(GBDVIB_SOURCE_DIR) + "/cases/";

std::string set_velocity(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "loading.platen_velocity_m_s=%.17g", v);
  return b;
}

}  // namespace

TEST(CaseWarnings, ThePlatenVelocityIsFarAboveQuasiStaticPastTheCriterion) {
  const CaseSpec base = load_case(kCases + "ucs_homogeneous.toml");
  EXPECT_TRUE(case_warnings(base).empty());
  // The edge: rho c v = 10 % of E eps_r, i.e. v = 0.1 sqrt(E/rho) eps_r.
  const Material& m = base.material;
  const double edge = kQuasiStaticWaveFraction * std::sqrt(m.E / m.rho) * m.eps_r;
  EXPECT_TRUE(case_warnings(load_case(kCases + "ucs_homogeneous.toml", {set_velocity(0.99 * edge)})).empty());
  const std::vector<std::string> w = case_warnings(load_case(kCases + "ucs_homogeneous.toml", {set_velocity(1.01 * edge)}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("loading.platen_velocity_m_s = "), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("far above quasi-static"), std::string::npos);
  EXPECT_NE(w[0].find("is 10 % of the stress"), std::string::npos) << w[0];
}

TEST(CaseWarnings, TheStiffestAndWeakestMineralDecides) {
  // A grain case: the mineral with the largest v / (c eps_r) sets the criterion.
  const CaseSpec g = load_case(kCases + "ucs_granite.toml");
  double worst = 0.0;
  for (const Material& m : g.minerals) worst = std::max(worst, 1.0 / (std::sqrt(m.E / m.rho) * m.eps_r));
  const double edge = kQuasiStaticWaveFraction / worst;
  EXPECT_TRUE(case_warnings(load_case(kCases + "ucs_granite.toml", {set_velocity(0.99 * edge)})).empty());
  EXPECT_EQ(case_warnings(load_case(kCases + "ucs_granite.toml", {set_velocity(1.01 * edge)})).size(), 1u);
}

TEST(CaseWarnings, TheApproachsWaveAgainstItsStress) {
  // The edge: rho c v_a = 10 % of approach_stress_MPa for the stiffest mineral (the largest rho c).
  const CaseSpec g = load_case(kCases + "ucs_granite.toml");
  double rho_c = 0.0;
  for (const Material& m : g.minerals) rho_c = std::max(rho_c, m.rho * std::sqrt(m.E / m.rho));
  const double stress = 40e6, edge = kQuasiStaticWaveFraction * stress / rho_c;  // m/s
  const auto with = [&](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "loading.approach_velocity_m_s=%.17g", v);
    return case_warnings(load_case(kCases + "ucs_granite.toml", {b, "loading.approach_stress_MPa=40"}));
  };
  EXPECT_TRUE(with(0.99 * edge).empty());
  const std::vector<std::string> w = with(1.01 * edge);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("loading.approach_velocity_m_s = "), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("is 10 % of loading.approach_stress_MPa = 40"), std::string::npos) << w[0];
}

TEST(CaseWarnings, AnSfutReferenceFromAnotherMeshIsNamed) {
  TempDir d("case_warnings_ref");
  const auto reference = [&](const std::string& mesh_size) {
    const CaseSpec ucs = load_case(kCases + "paper/ucs.toml", {"mesh.size_mm=" + mesh_size});
    gbdvib::testing::write(d.path / "summary.json",
                           "{\n  \"peak_stress_MPa\": 54.6,\n  \"resolved_case\": " + ucs.resolved_json + "\n}\n");
  };
  const std::vector<std::string> sfut{"sfut.reference_ucs_MPa=0",
                                      "sfut.reference_summary=\"" + (d.path / "summary.json").string() + "\""};
  reference("1.0");  // cases/paper/sfut.toml's own mesh
  EXPECT_TRUE(case_warnings(load_case(kCases + "paper/sfut.toml", sfut)).empty());
  reference("2.0");
  const std::vector<std::string> w = case_warnings(load_case(kCases + "paper/sfut.toml", sfut));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("its UCS was measured on another mesh (mesh.size_mm 2.0 there, 1.0 here)"), std::string::npos)
      << w[0];
  gbdvib::testing::write(d.path / "summary.json", "{\n  \"peak_stress_MPa\": 54.6\n}\n");
  const std::vector<std::string> old = case_warnings(load_case(kCases + "paper/sfut.toml", sfut));
  ASSERT_EQ(old.size(), 1u);
  EXPECT_NE(old[0].find("holds no resolved_case"), std::string::npos) << old[0];
}

TEST(CaseWarnings, ResolvedCaseValue) {
  const std::string j = R"({"peak": 1, "resolved_case": {"mesh": {"size_mm": 0.25, "file": "a \"b\".msh"},
    "stop": {"strain": 0.02}}})";
  EXPECT_EQ(resolved_case_value(j, "mesh", "size_mm"), "0.25");
  EXPECT_EQ(resolved_case_value(j, "mesh", "file"), "a \"b\".msh");
  EXPECT_EQ(resolved_case_value(j, "mesh", "strain"), "");  // in another section
  EXPECT_EQ(resolved_case_value(j, "geometry", "height_mm"), "");
  EXPECT_EQ(resolved_case_value(R"({"mesh": {"size_mm": 1}})", "mesh", "size_mm"), "");  // not in resolved_case
}
