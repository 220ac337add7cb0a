// Every skip by construction on (the default) against every skip off: the same bits, for the
// final state (state_digest) and for every field of every time-series row, on a granite UCS
// and a granite SFUT at quick resolution, and on a homogeneous case with every λ = 0 (the only
// scene where the angle kernel is skipped), and the nonlocal screen on the calibrated granite in
// tension and compression. Small specimens: the whole file runs in well under 30 s on one thread.
#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include "host/case/case_file.hpp"
#include "host/run/run.hpp"

using namespace gbdvib;

namespace {

CaseSpec small(const char* file, std::vector<std::string> sets) {
  sets.push_back("output.progress=false");
  return load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/" + file, sets);
}

RunOptions all_off() {
  RunOptions o;
  o.skip_angles = false;
  o.skip_interfaces = false;
  o.skip_crack_faces = false;
  o.fuse_step = false;
  o.nonlocal_refresh_steps = 0;
  return o;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Runs the case with every skip on and with every skip off; returns the two results.
std::pair<RunResult, RunResult> run_both(const CaseSpec& cs) {
  RunOptions on;
  on.tile_cells = 64;  // the fused step on small tiles: many parts, many nodes between them (late)
  return {run_case(cs, on), run_case(cs, all_off())};
}

void expect_identical(const RunResult& on, const RunResult& off) {
  ASSERT_FALSE(on.blew_up) << on.diagnosis;
  EXPECT_GT(on.series.back().broken_bonds, 0) << "the run must break bonds, or the crack-face skip is not tested";
  EXPECT_EQ(on.state_digest, off.state_digest);
  EXPECT_EQ(on.steps, off.steps);
  EXPECT_EQ(on.stop_reason, off.stop_reason);
  ASSERT_EQ(on.series.size(), off.series.size());
  for (std::size_t i = 0; i < on.series.size(); ++i) {
    const SeriesRow &a = on.series[i], &b = off.series[i];
    const double da[] = {a.time, a.strain, a.stress, a.U, a.K, a.W, a.D, a.R, a.ejected_mass, a.ejected_kinetic_energy};
    const double db[] = {b.time, b.strain, b.stress, b.U, b.K, b.W, b.D, b.R, b.ejected_mass, b.ejected_kinetic_energy};
    for (std::size_t k = 0; k < sizeof da / sizeof da[0]; ++k)
      ASSERT_TRUE(same_bits(da[k], db[k])) << "row " << i << ", double field " << k << ": " << da[k] << " vs " << db[k];
    const long long ia[] = {a.broken_bonds, a.broken_angles, a.intra_tensile, a.intra_shear, a.inter_tensile,
                            a.inter_shear, a.broken_cells, a.ejected_fragments, (long long)a.phase};
    const long long ib[] = {b.broken_bonds, b.broken_angles, b.intra_tensile, b.intra_shear, b.inter_tensile,
                            b.inter_shear, b.broken_cells, b.ejected_fragments, (long long)b.phase};
    for (std::size_t k = 0; k < sizeof ia / sizeof ia[0]; ++k)
      ASSERT_EQ(ia[k], ib[k]) << "row " << i << ", integer field " << k;
  }
  EXPECT_EQ(on.release.done, off.release.done);
  EXPECT_EQ(on.release.step, off.release.step);
}

}  // namespace

TEST(SkipsBitwise, GraniteUcs) {
  const auto [on, off] = run_both(small("paper/ucs.toml", {"geometry.height_mm=24", "geometry.thickness_mm=12"}));
  expect_identical(on, off);
}

TEST(SkipsBitwise, GraniteSfut) {
  const CaseSpec cs = small("paper/sfut.toml", {"geometry.height_mm=30", "geometry.thickness_mm=15",
                                                "sfut.reference_ucs_MPa=60", "sfut.after_failure_time_s=5e-4",
                                                "output.pictures=false", "output.snapshot_events=false"});
  const auto [on, off] = run_both(cs);
  expect_identical(on, off);
  EXPECT_TRUE(on.release.done) << "the SFUT must reach its release, or the unloading phase is not tested";
}

TEST(SkipsBitwise, HomogeneousEveryLambdaZero) {
  const CaseSpec cs = small("ucs_homogeneous.toml",
                            {"geometry.height_mm=20", "geometry.thickness_mm=10", "mesh.size_mm=1", "material.mu=0.25"});
  const auto [on, off] = run_both(cs);
  EXPECT_FALSE(on.angle_kernel);
  EXPECT_TRUE(off.angle_kernel);
  expect_identical(on, off);
}

// The nonlocal tensile reading's screen (kernels/nonlocal_screen.hpp) on the fifth calibration's
// granite (intact neighbours averaged over 2 mm), with its refresh every 64 steps and every 5:
// the same bits as the average taken everywhere, while taking it far less often.
void expect_screen_identical(const CaseSpec& cs) {
  const auto [on, off] = run_both(cs);
  expect_identical(on, off);
  EXPECT_GT(on.series.back().inter_tensile, 0) << "boundaries must fail in tension, or the screen decides nothing";
  EXPECT_EQ(off.nonlocal_averages, -1) << "refresh 0: no screen";
  ASSERT_GT(on.nonlocal_cell_passes, 0);
  EXPECT_GT(on.nonlocal_averages, 0);
  EXPECT_LT(on.nonlocal_averages, on.nonlocal_cell_passes / 2) << "the screen must skip most averages";
  RunOptions often;
  often.nonlocal_refresh_steps = 5;
  const RunResult five = run_case(cs, often);
  EXPECT_EQ(five.state_digest, off.state_digest);
  EXPECT_GT(five.nonlocal_averages, on.nonlocal_averages) << "a refresh every 5 steps takes more averages";
}

TEST(SkipsBitwise, NonlocalScreenInTension) {
  expect_screen_identical(small("paper/calibrated_intact/tension.toml",
                                {"geometry.height_mm=24", "geometry.thickness_mm=12", "output.pictures=false"}));
}

TEST(SkipsBitwise, NonlocalScreenInCompression) {
  expect_screen_identical(small("paper/calibrated_intact/ucs.toml", {"geometry.height_mm=24", "geometry.thickness_mm=12",
                                                                     "loading.platen_velocity_m_s=0.2",
                                                                     "output.pictures=false"}));
}

TEST(SkipsBitwise, NonlocalScreenInTensionInFloat) {  // the margin of float's rounding
  expect_screen_identical(small("paper/calibrated_intact/tension.toml", {"geometry.height_mm=24", "geometry.thickness_mm=12",
                                                                         "solver.precision=float", "output.pictures=false"}));
}
