// The paper's granite (cases/granite.toml) in direct tension and uniaxial compression on a
// small specimen at the quick mesh: both run to failure with intra- and inter-granular cracks
// ("intra-granular and inter-granular cracks both have been observed", section 3.2), in
// tension the inter-granular cracks come first and dominate, and compression shows all four
// classes. (On an isotropic mesh a tension specimen's intra-granular cracks are angle
// ruptures: no grain bond reaches ε_r before the interfaces have opened the main crack. The
// frontal lattice, with bonds along the load, made a few intra-granular tensile ones.)
#include <gtest/gtest.h>

#include <filesystem>

#include "host/case/case_file.hpp"
#include "host/run/run.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
namespace fs = std::filesystem;

namespace {

// The tension specimen is 50 × 25 mm, the compression one 30 × 15 mm.
RunResult run_small(const char* file, const char* height, const char* thickness) {
  const CaseSpec cs = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/" + file,
                                {height, thickness, "output.progress=false"});
  return run_case(cs, RunOptions{});
}

void expect_classes(const RunResult& r, bool all_four) {
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  EXPECT_EQ(r.stop_reason, "stress fell below stop.post_peak_fraction of the peak");
  const SeriesRow& end = r.series.back();
  if (all_four) {
    EXPECT_GT(end.intra_tensile, 0);
  }
  EXPECT_GT(end.intra_shear, 0);
  EXPECT_GT(end.inter_tensile, 0);
  EXPECT_GT(end.inter_shear, 0);
  EXPECT_EQ(end.broken_bonds, end.intra_tensile + end.inter_tensile + end.inter_shear);
  EXPECT_EQ(end.broken_angles, end.intra_shear);
  std::printf("peak %.2f MPa at strain %.5f, E %.2f GPa; cracks: intra tensile %lld, intra shear %lld, inter "
              "tensile %lld, inter shear %lld; energy balance error %.2f %%\n",
              r.peak_stress * 1e-6, r.strain_at_peak, r.youngs_modulus * 1e-9, end.intra_tensile, end.intra_shear,
              end.inter_tensile, end.inter_shear, 100 * r.balance_error);
}

}  // namespace

TEST(Granite, DirectTensionInterGranularFirstAndDominant) {
  const RunResult r = run_small("tension_granite.toml", "geometry.height_mm=50", "geometry.thickness_mm=25");
  expect_classes(r, false);
  for (const SeriesRow& row : r.series) {
    const long long inter = row.inter_tensile + row.inter_shear, intra = row.intra_tensile + row.intra_shear;
    if (inter + intra == 0) continue;
    EXPECT_GT(inter, 0) << "first cracks at t " << row.time << " s";
    EXPECT_EQ(intra, 0) << "first cracks at t " << row.time << " s";
    break;
  }
  const SeriesRow& end = r.series.back();
  EXPECT_GT(end.inter_tensile + end.inter_shear, end.intra_tensile + end.intra_shear);
}

TEST(Granite, UniaxialCompressionToFailure) {
  const RunResult r = run_small("ucs_granite.toml", "geometry.height_mm=30", "geometry.thickness_mm=15");
  expect_classes(r, true);
  // compression breaks more than tension, with more intra-granular cracks (the paper, 3.3)
  const SeriesRow& end = r.series.back();
  EXPECT_GT(end.intra_tensile + end.intra_shear, end.inter_tensile + end.inter_shear);
}

TEST(Granite, PostPeakEventComesAfterTheTruePeak) {
  // A case where the post-peak event was once taken too early: the paper's tension at 0.2 m/s
  // with a sudden start and the old readings (boundary contact area, whole-bond E_gb),
  // 100 × 50 mm at 1 mm. Early grazing-corner cracks
  // pass the 0.5 %-of-cells gate and the start-up wave dips 3 % below its own crest long before
  // the peak: the event taken at the first such dip was at step 1,201 (the peak near step
  // 2,870). Decided after the peak, it must come after it.
  const fs::path out = gbdvib::testing::program_temp_dir("gbdvib_granite_") / "post_peak";
  const CaseSpec cs = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/tension.toml",
                                {"loading.ramp_time_s=0", "loading.platen_velocity_m_s=0.2",
                                 "grain_boundary.contact_area=\"boundary\"", "grain_boundary.stiffness=\"cell\"",
                                 "output.progress=false", "output.snapshot_events=false"});
  RunOptions opt;
  opt.out_dir = out.string();
  const RunResult r = run_case(cs, opt);
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  long long post_peak_step = -1;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("failure_post_peak_", 0) == 0) post_peak_step = std::stoll(name.substr(18, 9));
  }
  ASSERT_GE(post_peak_step, 0) << "no post_peak picture";
  // no ramp: the platen displacement is v t, the strain v t / H
  const double peak_step = r.strain_at_peak * cs.height / (cs.platen_velocity * r.dt);
  std::printf("peak %.3f MPa at step %.0f; post_peak picture at step %lld\n", r.peak_stress * 1e-6, peak_step,
              post_peak_step);
  EXPECT_GT(double(post_peak_step), peak_step);
}
