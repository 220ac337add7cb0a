// run_figures (host/run/run_figures.hpp): a run's headline numbers from a made-up time series and
// fragment statistics, against values worked by hand; summary.json's numbers when one is not
// finite.
#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "host/case/case_file.hpp"
#include "host/run/run_figures.hpp"
#include "host/run/run_output.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;

namespace {

SeriesRow row(double stress_MPa, long long intra_tensile, long long inter_shear) {
  SeriesRow r{};
  r.stress = stress_MPa * 1e6;
  r.intra_tensile = intra_tensile;
  r.inter_shear = inter_shear;
  r.broken_bonds = intra_tensile + inter_shear;
  r.broken_angles = 0;
  return r;
}

std::map<std::string, double> by_name(const std::vector<HeadlineFigure>& f) {
  std::map<std::string, double> m;
  for (const HeadlineFigure& g : f) m[g.name] = g.value;
  return m;
}

std::vector<std::string> names(const std::vector<HeadlineFigure>& f) {
  std::vector<std::string> n;
  for (const HeadlineFigure& g : f) n.push_back(g.name);
  return n;
}

// A uniaxial run: stress 10, 20, 30, 40 (the peak), 35 MPa; the first intra-granular tensile
// crack at 20 MPa, the first inter-granular (shear) one at 30 MPa.
RunResult uniaxial_run() {
  RunResult r;
  r.series = {row(10, 0, 0), row(20, 2, 0), row(30, 3, 1), row(40, 5, 4), row(35, 7, 9)};
  r.peak_stress = 40e6;
  r.strain_at_peak = 1.5e-3;
  r.youngs_modulus = 42.5e9;
  r.balance_error = 2e-4;
  r.steps = 12345;
  r.wall_s = 6.5;
  return r;
}

}  // namespace

TEST(RunFigures, UniaxialFromTheSeriesAndTheBurst) {
  CaseSpec cs;
  cs.test = TestKind::uniaxial_compression;
  FragmentStats b;
  b.tensile_shear_ratio = 0.4375;
  b.failure_area = 12.5e-6;
  b.failure_area_fraction = 0.03;
  b.fragments = 3;
  RunResult r = uniaxial_run();
  r.failure_band_width = 4.5e-3;
  // angle 62.5°, centre offset 0, 100 cracks: a quarter of them, on 8 % of the area, covering 0.9, at 0.45 H
  r.failure_band = FailureBand{62.5, 0.0, 100, 0.25, 0.08, 0.9, 0.45};
  const std::vector<HeadlineFigure> f = run_figures(cs, r, b);
  // The order is part of the output: summary.json's figures and the study tables' columns.
  EXPECT_EQ(names(f), (std::vector<std::string>{
                          "peak_stress_MPa", "strain_at_peak", "youngs_modulus_GPa", "broken_bonds", "broken_angles",
                          "intra_granular_tensile", "intra_granular_shear", "inter_granular_tensile",
                          "inter_granular_shear", "onset_first_crack_fraction", "onset_inter_granular_fraction",
                          "onset_intra_granular_fraction", "onset_1pct_cracks_fraction",
                          "onset_1pct_inter_granular_fraction", "onset_1pct_intra_granular_fraction", "tensile_shear_ratio", "failure_area_mm2",
                          "failure_area_fraction", "fragments", "failure_band_width_mm", "failure_band_angle_deg",
                          "failure_band_share", "failure_band_area_fraction", "failure_band_coverage",
                          "failure_band_height_fraction", "energy_balance_error", "steps", "wall_time_s"}));
  const auto v = by_name(f);
  const std::pair<const char*, double> band_figures[] = {
      {"failure_band_width_mm", 4.5}, {"failure_band_angle_deg", 62.5}, {"failure_band_share", 0.25},
      {"failure_band_area_fraction", 0.08}, {"failure_band_coverage", 0.9}, {"failure_band_height_fraction", 0.45}};
  for (const auto& [name, want] : band_figures) EXPECT_NEAR(v.at(name), want, 1e-15) << name;
  EXPECT_DOUBLE_EQ(v.at("peak_stress_MPa"), 40.0);
  EXPECT_EQ(v.at("strain_at_peak"), 1.5e-3);
  EXPECT_DOUBLE_EQ(v.at("youngs_modulus_GPa"), 42.5);
  // The counts are the last row's, not the peak's.
  EXPECT_EQ(v.at("broken_bonds"), 16.0);
  EXPECT_EQ(v.at("broken_angles"), 0.0);
  EXPECT_EQ(v.at("intra_granular_tensile"), 7.0);
  EXPECT_EQ(v.at("inter_granular_shear"), 9.0);
  EXPECT_EQ(v.at("intra_granular_shear"), 0.0);
  // Onsets: the stress of the first row with a crack of the class over the peak.
  EXPECT_DOUBLE_EQ(v.at("onset_first_crack_fraction"), 20.0 / 40.0);
  EXPECT_DOUBLE_EQ(v.at("onset_intra_granular_fraction"), 20.0 / 40.0);
  EXPECT_DOUBLE_EQ(v.at("onset_inter_granular_fraction"), 30.0 / 40.0);
  EXPECT_EQ(v.at("tensile_shear_ratio"), 0.4375);
  EXPECT_DOUBLE_EQ(v.at("failure_area_mm2"), 12.5);
  EXPECT_EQ(v.at("failure_area_fraction"), 0.03);
  EXPECT_EQ(v.at("fragments"), 3.0);
  EXPECT_EQ(v.at("energy_balance_error"), 2e-4);
  EXPECT_EQ(v.at("steps"), 12345.0);
  EXPECT_EQ(v.at("wall_time_s"), 6.5);
}

// The 1 % onsets: the first sample holding 1 % of the class's cracks at the peak sample (rounded
// up, at least one); the cracks after the peak do not count. Inter-granular (shear) cracks 1, 3,
// 150, 400, 1000 at 10-50 MPa, 5000 at 45 MPa after the peak: 1 % of 1000 is 10, first held at
// 30 MPa; the first crack is at 10 MPa. Intra-granular: 2 at the peak, so one suffices (40 MPa).
TEST(RunFigures, OnsetAtOnePercentOfThePeaksCracks) {
  CaseSpec cs;
  cs.test = TestKind::uniaxial_compression;
  RunResult r;
  r.series = {row(10, 0, 1), row(20, 0, 3), row(30, 0, 150), row(40, 1, 400), row(50, 2, 1000), row(45, 9, 5000)};
  r.peak_stress = 50e6;
  const auto v = by_name(run_figures(cs, r, FragmentStats{}));
  EXPECT_DOUBLE_EQ(v.at("onset_inter_granular_fraction"), 10.0 / 50.0);
  EXPECT_DOUBLE_EQ(v.at("onset_1pct_inter_granular_fraction"), 30.0 / 50.0);
  EXPECT_DOUBLE_EQ(v.at("onset_1pct_intra_granular_fraction"), 40.0 / 50.0);
  EXPECT_DOUBLE_EQ(v.at("onset_1pct_cracks_fraction"), 30.0 / 50.0);  // 1002 at the peak: 11 needed
  for (SeriesRow& w : r.series) w.intra_tensile = 0;
  EXPECT_EQ(by_name(run_figures(cs, r, FragmentStats{})).at("onset_1pct_intra_granular_fraction"), 1.0);
}

// No crack of a class: its onset is 1 (the peak); no series at all: zeros for the counts.
TEST(RunFigures, OnsetIsOneWithoutACrack) {
  CaseSpec cs;
  cs.test = TestKind::uniaxial_compression;
  RunResult r = uniaxial_run();
  for (SeriesRow& w : r.series) {
    w.inter_shear = 0;
    w.broken_bonds = w.intra_tensile;
  }
  auto v = by_name(run_figures(cs, r, FragmentStats{}));
  EXPECT_EQ(v.at("onset_inter_granular_fraction"), 1.0);
  EXPECT_DOUBLE_EQ(v.at("onset_first_crack_fraction"), 0.5);
  r.series.clear();
  v = by_name(run_figures(cs, r, FragmentStats{}));
  EXPECT_EQ(v.at("broken_bonds"), 0.0);
  EXPECT_EQ(v.at("onset_first_crack_fraction"), 1.0);
  EXPECT_EQ(v.at("failure_band_share"), 0.0);  // nothing broke: no band
  EXPECT_EQ(v.at("failure_band_angle_deg"), 0.0);
}

TEST(RunFigures, ConfinedLeadsWithItsPressure) {
  CaseSpec cs;
  cs.test = TestKind::confined_compression;
  cs.confining_pressure = 25e6;
  const std::vector<HeadlineFigure> f = run_figures(cs, uniaxial_run(), FragmentStats{});
  ASSERT_FALSE(f.empty());
  EXPECT_EQ(f[0].name, "confining_pressure_MPa");
  EXPECT_DOUBLE_EQ(f[0].value, 25.0);
}

// The SFUT's: the release, the burst, the largest kinetic energies over the series, the ratios
// to the strain energy at the release, and the account of what flies when there is one.
TEST(RunFigures, SfutReleaseBurstAndFlyingAccount) {
  CaseSpec cs;
  cs.test = TestKind::sfut;
  RunResult r = uniaxial_run();
  r.series[1].ejected_kinetic_energy = 3.0;
  r.series[2].ejected_kinetic_energy = 8.0;  // the largest
  r.series[4].ejected_kinetic_energy = 5.0;
  r.series[3].flying_kinetic_energy = 11.0;  // the largest
  r.series[4].flying_kinetic_energy = 9.0;
  r.release.stress = 32e6;
  r.release.strain = 1.2e-3;
  r.release.strain_energy = 40.0;
  FragmentStats b;
  b.ejected = 2;
  b.ejected_kinetic_energy = 6.0;
  b.flying_kinetic_energy = 10.0;
  b.crater_area = 3e-6;
  b.crater_depth = 4e-3;
  b.crater_height = 7e-3;
  b.crater_cell_depth = 2e-3;
  b.crater_fill = 0.5;
  b.crater_apex_fraction = 0.25;
  b.grain_area = 2.5e-6;
  auto v = by_name(run_figures(cs, r, b));
  EXPECT_DOUBLE_EQ(v.at("release_stress_MPa"), 32.0);
  EXPECT_EQ(v.at("release_strain"), 1.2e-3);
  EXPECT_EQ(v.at("release_strain_energy_J_per_m"), 40.0);
  EXPECT_EQ(v.at("ejected_fragments"), 2.0);
  EXPECT_EQ(v.at("max_ejected_kinetic_energy_J_per_m"), 8.0);
  EXPECT_EQ(v.at("max_flying_kinetic_energy_J_per_m"), 11.0);
  EXPECT_DOUBLE_EQ(v.at("ejected_kinetic_energy_ratio"), 6.0 / 40.0);
  EXPECT_DOUBLE_EQ(v.at("flying_kinetic_energy_ratio"), 10.0 / 40.0);
  EXPECT_DOUBLE_EQ(v.at("crater_area_mm2"), 3.0);
  EXPECT_DOUBLE_EQ(v.at("crater_depth_mm"), 4.0);
  EXPECT_DOUBLE_EQ(v.at("crater_height_mm"), 7.0);
  EXPECT_DOUBLE_EQ(v.at("crater_cell_depth_mm"), 2.0);
  EXPECT_EQ(v.at("crater_fill"), 0.5);
  EXPECT_EQ(v.at("crater_apex_fraction"), 0.25);
  EXPECT_DOUBLE_EQ(v.at("size_class_grain_area_mm2"), 2.5);
  EXPECT_EQ(v.count("flying_pieces"), 0u);  // no account: no release seen, or a blow-up

  FlyingEnergy e;
  e.pieces.resize(3);
  e.unexplained = 2;
  e.unexplained_fragments = 1;
  e.max_ratio = 1.75;
  e.kinetic = 7.0;
  e.reach_at_release = 4.0;
  e.reach_peak = 6.0;
  r.flying = e;
  v = by_name(run_figures(cs, r, b));
  EXPECT_EQ(v.at("flying_pieces"), 3.0);
  EXPECT_EQ(v.at("flying_pieces_unexplained"), 2.0);
  EXPECT_EQ(v.at("flying_fragments_unexplained"), 1.0);
  EXPECT_EQ(v.at("flying_max_kinetic_over_reach"), 1.75);
  EXPECT_EQ(v.at("flying_pieces_kinetic_energy_J_per_m"), 7.0);
  EXPECT_EQ(v.at("flying_pieces_reach_at_release_J_per_m"), 4.0);
  EXPECT_EQ(v.at("flying_pieces_reach_peak_J_per_m"), 6.0);

  // No strain energy at the release: the ratios are 0, not a division by zero.
  r.release.strain_energy = 0.0;
  v = by_name(run_figures(cs, r, b));
  EXPECT_EQ(v.at("ejected_kinetic_energy_ratio"), 0.0);
}

// summary.json is JSON: a figure or a number that is not finite (a modulus without a loading
// phase, a ratio of nothing) is written null, never nan or inf, which no JSON reader takes.
TEST(RunFigures, SummaryWritesNullForANumberThatIsNotFinite) {
  const gbdvib::testing::TempDir d("summary_null");
  const CaseSpec cs = parse_case("", "summary_null.toml", {}, d.path.string());
  RunResult r = uniaxial_run();
  r.youngs_modulus = std::numeric_limits<double>::quiet_NaN();
  r.figures = {{"finite_MPa", 1.5}, {"not_a_number", std::numeric_limits<double>::quiet_NaN()},
               {"infinite", std::numeric_limits<double>::infinity()},
               {"minus_infinite", -std::numeric_limits<double>::infinity()}};
  write_summary(d / "summary.json", cs, r, FragmentStats{}, 0, 0, 1);
  const std::string s = gbdvib::testing::read(d.path / "summary.json");
  EXPECT_NE(s.find("\"youngs_modulus_GPa\": null,"), std::string::npos);
  EXPECT_NE(s.find("\"figures\": {\"finite_MPa\": 1.5, \"not_a_number\": null, \"infinite\": null, "
                   "\"minus_infinite\": null}"),
            std::string::npos)
      << s;
  for (const char* bad : {": nan", ": -nan", ": inf", ": -inf"}) EXPECT_EQ(s.find(bad), std::string::npos) << bad;
  EXPECT_FALSE(d.has_tmp_files());
}
