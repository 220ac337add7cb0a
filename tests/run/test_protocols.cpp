// The protocols of the lab tests beyond uniaxial loading: the confining loads of confined
// compression, the SFUT's lateral holds and their release, and whole runs of both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "host/case/case_file.hpp"
#include "host/run/protocol.hpp"
#include "host/run/run.hpp"
#include "host/io/state_file.hpp"

using namespace gbdvib;

namespace {

const std::string kPaper = std::string(GBDVIB_SOURCE_DIR) + "/cases/paper/";

// A small homogeneous specimen: 20 mm x 40 mm at 1 mm, smooth platens.
CaseSpec homogeneous(TestKind test) {
  CaseSpec cs;
  cs.name = "protocol";
  cs.height = 0.040;
  cs.thickness = 0.020;
  cs.mesh_size = 0.001;
  cs.test = test;
  cs.platens = Platens::smooth;
  cs.platen_velocity = 0.2;
  cs.sample_every = 50;
  cs.progress = false;
  return cs;
}

}  // namespace

TEST(Protocols, ConfiningLoadsSumToPressureTimesHeight) {
  CaseSpec cs = homogeneous(TestKind::confined_compression);
  cs.confining_pressure = 12e6;
  cs.confining_stage = ConfiningStage::lateral;  // the lateral faces' loads alone
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const Constraints bc = make_platens(mesh, cs);
  double left = 0, right = 0, fy = 0;
  const std::set<int> l(bc.left.begin(), bc.left.end());
  for (std::size_t k = 0; k < bc.load_nodes.size(); ++k) {
    (l.count(bc.load_nodes[k]) ? left : right) += bc.load_fx[k];
    fy += std::abs(bc.load_fy[k]);
  }
  // p · H on each face, pointing inwards, exactly the face's length (N per m).
  EXPECT_NEAR(left, 12e6 * 0.040, 1e-9 * 12e6 * 0.040);
  EXPECT_NEAR(right, -12e6 * 0.040, 1e-9 * 12e6 * 0.040);
  EXPECT_EQ(fy, 0.0);
  EXPECT_EQ(bc.load_nodes.size(), bc.left.size() + bc.right.size());
}

TEST(Protocols, HydrostaticStageLoadsTheTopFaceAndFreesItOfThePlaten) {
  CaseSpec cs = homogeneous(TestKind::confined_compression);
  cs.confining_pressure = 12e6;
  cs.confining_stage = ConfiningStage::hydrostatic;
  cs.platens = Platens::rough;
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const Constraints bc = make_platens(mesh, cs);
  const std::set<int> top(bc.top.begin(), bc.top.end());
  double fx = 0, fy = 0;
  for (std::size_t k = 0; k < bc.load_nodes.size(); ++k) {
    fx += bc.load_fx[k];
    fy += bc.load_fy[k];
    if (bc.load_fy[k] != 0.0) {
      EXPECT_TRUE(top.count(bc.load_nodes[k])) << "a y load off the top face, node " << bc.load_nodes[k];
    }
  }
  // p · T on the top face, pointing down (N per m); the lateral faces' loads cancel.
  EXPECT_NEAR(fy, -12e6 * 0.020, 1e-9 * 12e6 * 0.020);
  EXPECT_NEAR(fx, 0.0, 1e-9 * 12e6 * 0.040);
  EXPECT_EQ(bc.load_nodes.size(), bc.left.size() + bc.right.size() + bc.top.size());
  // During the stage the top face is free in y and keeps its rough x hold; the rest as the platens.
  ASSERT_EQ(bc.confining_mask.size(), bc.mask.size());
  for (std::size_t k = 0; k < bc.held.size(); ++k) {
    if (top.count(bc.held[k])) {
      EXPECT_EQ(bc.confining_mask[k], 1u) << "top node " << bc.held[k];
      EXPECT_EQ(bc.mask[k], 3u) << "top node " << bc.held[k];
    } else {
      EXPECT_EQ(bc.confining_mask[k], bc.mask[k]) << "node " << bc.held[k];
    }
  }
  cs.confining_stage = ConfiningStage::lateral;
  EXPECT_TRUE(make_platens(mesh, cs).confining_mask.empty());
}

// The stress the platen starts from (the axial stress at the stage's end): after a hydrostatic stage the specimen is at σ1 = σ3 (a
// homogeneous specimen with smooth platens under a uniform pressure on all four faces: the
// stress is σ3 everywhere); after a lateral stage the held top face takes only the plane-strain
// Poisson share of σ3, ν' σ3 with ν' the specimen's in-plane Poisson ratio (below 1/2).
TEST(Protocols, HydrostaticStageStartsTheLoadingAtSigma1EqualsSigma3) {
  for (ConfiningStage stage : {ConfiningStage::hydrostatic, ConfiningStage::lateral}) {
    CaseSpec cs = homogeneous(TestKind::confined_compression);
    cs.confining_pressure = 20e6;  // the default ramp (1 ms) and hold (0.5 ms): the stage ends at rest
    cs.confining_stage = stage;
    cs.stop_strain = 1e-4;
    const RunResult r = run_case(cs, RunOptions{});
    ASSERT_FALSE(r.blew_up) << r.diagnosis;
    // The last sample of the stage (the platen's own start sends a wave of ρ c v, about 1 MPa here).
    const auto loading = std::find_if(r.series.begin(), r.series.end(), [](const SeriesRow& s) { return s.phase == Phase::loading; });
    ASSERT_NE(loading, r.series.end());
    ASSERT_NE(loading, r.series.begin());
    const auto first = std::prev(loading);
    ASSERT_EQ(first->phase, Phase::confining);
    if (stage == ConfiningStage::hydrostatic) {
      EXPECT_NEAR(first->stress / 20e6, 1.0, 0.02) << first->stress * 1e-6 << " MPa";
    } else {
      EXPECT_GT(first->stress / 20e6, 0.05) << first->stress * 1e-6 << " MPa";
      EXPECT_LT(first->stress / 20e6, 0.5) << first->stress * 1e-6 << " MPa";
    }
    EXPECT_LT(r.balance_error, 0.02);  // the top face's load works while it moves, and is booked
    EXPECT_EQ(r.series.back().broken_bonds + r.series.back().broken_angles, 0);  // elastic throughout
  }
}

// The state the hydrostatic stage ends in, from the nodes: a homogeneous specimen under one
// pressure on all four faces with smooth platens is strained evenly, ε_xx = ε_yy < 0 (a top load
// alone would widen it, the lateral loads alone with the top held would leave ε_yy = 0).
TEST(Protocols, HydrostaticStageStrainsTheSpecimenEvenly) {
  CaseSpec cs = homogeneous(TestKind::confined_compression);
  cs.confining_pressure = 20e6;
  cs.confining_stage = ConfiningStage::hydrostatic;
  cs.stop_time = cs.confining_ramp_time + cs.confining_hold_time;  // the run ends with the stage
  const std::string dir = ::testing::TempDir() + "gbdvib_hydrostatic_strain";
  RunOptions opt;
  opt.out_dir = dir;
  const RunResult r = run_case(cs, opt);
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const Constraints bc = make_platens(mesh, cs);
  const StateSnapshot st = read_state(dir + "/final_state.h5");
  auto mean_dx = [&](const std::vector<int>& face) {
    double s = 0;
    for (int n : face) s += st.x[n] - mesh.x[n];
    return s / double(face.size());
  };
  double dy = 0;
  for (int n : bc.top) dy += st.y[n] - mesh.y[n];
  dy /= double(bc.top.size());
  const double exx = (mean_dx(bc.right) - mean_dx(bc.left)) / cs.thickness, eyy = dy / cs.height;
  EXPECT_LT(eyy, 0.0);
  EXPECT_NEAR(exx / eyy, 1.0, 0.05) << "eps_xx " << exx << ", eps_yy " << eyy;
}

TEST(Protocols, SfutHoldsBothFacesAndReleasesTheRightOne) {
  CaseSpec cs = homogeneous(TestKind::sfut);
  cs.platens = Platens::rough;
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const Constraints bc = make_platens(mesh, cs);
  const std::vector<std::uint8_t> after = held_masks_after_release(bc);
  const std::set<int> left(bc.left.begin(), bc.left.end()), right(bc.right.begin(), bc.right.end()),
      platen_nodes = [&] {
        std::set<int> s(bc.top.begin(), bc.top.end());
        s.insert(bc.bottom.begin(), bc.bottom.end());
        return s;
      }();
  int freed = 0;
  for (std::size_t k = 0; k < bc.held.size(); ++k) {
    const int n = bc.held[k];
    if (left.count(n) || right.count(n)) {
      EXPECT_TRUE(bc.mask[k] & 1u) << "lateral node " << n << " not held in x";
    }
    if (left.count(n)) {
      EXPECT_EQ(after[k], bc.mask[k]);
    }
    if (right.count(n) && !platen_nodes.count(n)) {
      EXPECT_EQ(after[k], 0u) << "right-face node " << n << " still held";
      ++freed;
    }
    if (right.count(n) && platen_nodes.count(n)) {
      EXPECT_EQ(after[k], 3u);  // a rough platen's corner
    }
  }
  EXPECT_EQ(freed, int(bc.right.size()) - 2);
}

TEST(Protocols, ConfinedStrengthRisesWithPressure) {
  double last = 0.0;
  for (double p : {0.0, 20e6}) {
    CaseSpec cs = homogeneous(TestKind::confined_compression);
    cs.confining_pressure = p;
    cs.confining_ramp_time = 3e-4;
    cs.confining_hold_time = 1e-4;
    cs.stop_post_peak_fraction = 0.8;
    const RunResult r = run_case(cs, RunOptions{});
    ASSERT_FALSE(r.blew_up) << r.diagnosis;
    EXPECT_GT(r.peak_stress, last + 0.5 * p) << "sigma_3 = " << p * 1e-6 << " MPa";
    // The work of the confining loads is in the balance.
    EXPECT_LT(r.balance_error, 0.02) << "sigma_3 = " << p * 1e-6 << " MPa";
    last = r.peak_stress;
  }
}

TEST(Protocols, SfutReleasesAtTheFractionAndFreesTheRightFace) {
  CaseSpec cs = homogeneous(TestKind::sfut);
  cs.sfut.reference_ucs = 100e6;
  cs.sfut.release_fraction = 0.8;
  cs.stop_strain = 0.0;  // set below, just past the release
  // Run once to the strain limit past the release: the stress rises roughly linearly, so
  // 80 MPa comes near 80 MPa / (laterally held modulus).
  cs.stop_strain = 0.006;
  const std::string dir = ::testing::TempDir() + "gbdvib_sfut_release";
  RunOptions opt;
  opt.out_dir = dir;
  const RunResult r = run_case(cs, opt);
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  ASSERT_TRUE(r.release.done) << "the stress never reached 80 MPa: peak " << r.peak_stress * 1e-6 << " MPa";
  EXPECT_GE(r.release.stress, 80e6);
  EXPECT_LT(std::abs(r.release.stress / 80e6 - 1.0), 0.02) << r.release.stress * 1e-6 << " MPa";
  // After the release the right face moves in x; the left face stays where it was.
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const Constraints bc = make_platens(mesh, cs);
  const StateSnapshot st = read_state(dir + "/final_state.h5");
  const std::set<int> platen_nodes = [&] {
    std::set<int> s(bc.top.begin(), bc.top.end());
    s.insert(bc.bottom.begin(), bc.bottom.end());
    return s;
  }();
  int moved = 0, inner = 0;
  for (int n : bc.left) EXPECT_EQ(st.x[n], mesh.x[n]) << "left-face node " << n;
  for (int n : bc.right) {
    if (platen_nodes.count(n)) continue;
    ++inner;
    moved += st.x[n] > mesh.x[n] + 1e-9;  // bulging out of the free face
  }
  EXPECT_EQ(moved, inner);
  // The strain energy at the release is recorded, and the phases follow each other.
  EXPECT_GT(r.release.strain_energy, 0.0);
  bool seen_unloading = false;
  for (const SeriesRow& row : r.series) {
    if (row.phase == Phase::unloading) seen_unloading = true;
    if (seen_unloading) {
      EXPECT_NE(row.phase, Phase::loading);
    }
  }
  EXPECT_TRUE(seen_unloading);
}

// sfut.release_speed_m_s: the right face's support retreats as a wall that only pushes, instead
// of vanishing at once. An elastic specimen (no ruptures) released at 80 MPa, at once and by a
// wall at 0.1 m/s (the face's elastic recovery, 0.038 mm, takes about 0.4 ms, some 35 P-wave
// transits of its 20 mm width): the sudden release rings with the kinetic energy of the release
// wave, the wall leaves a small fraction of it; both close the energy balance (the wall's work
// is in the external work), and the face stops short of the wall's travel: its nodes have left
// it. Measured: 2.17 J/m sudden, 0.028 J/m with the wall; balance error 8.9e-5 both; the face
// 0.038 mm out, the wall 0.100 mm.
TEST(Protocols, SfutRetreatingWallUnloadsTheFaceWithoutTheReleaseWave) {
  CaseSpec cs = homogeneous(TestKind::sfut);
  cs.material.eps_r = 1.0;  // elastic: what rings is the release alone
  cs.material.eps_theta = 1.0;
  cs.sfut.reference_ucs = 100e6;
  cs.sfut.release_fraction = 0.8;
  cs.stop_strain = 0.006;  // past the release (the test above)
  const RunResult first = run_case(cs, RunOptions{});
  ASSERT_TRUE(first.release.done);
  const double window = 5e-4, v_wall = 0.1;  // s after the release, m/s
  cs.stop_strain = 1.0;
  cs.stop_time = first.release.time + 2.0 * window;
  auto ke_max = [&](const RunResult& r) {  // J/m over the window
    double k = 0.0;
    for (const SeriesRow& row : r.series)
      if (row.time > r.release.time && row.time <= r.release.time + window) k = std::max(k, row.K);
    return k;
  };
  const RunResult sudden = run_case(cs, RunOptions{});
  cs.sfut.release_speed = v_wall;
  const std::string dir = ::testing::TempDir() + "gbdvib_sfut_wall";
  RunOptions opt;
  opt.out_dir = dir;
  const RunResult wall = run_case(cs, opt);
  ASSERT_FALSE(sudden.blew_up || wall.blew_up) << sudden.diagnosis << wall.diagnosis;
  ASSERT_EQ(wall.release.step, sudden.release.step);  // the same loading up to the release
  EXPECT_EQ(sudden.series.back().broken_bonds + wall.series.back().broken_bonds, 0);
  const double k_s = ke_max(sudden), k_w = ke_max(wall);
  ASSERT_GT(k_s, 0.0);
  EXPECT_LT(k_w, 0.1 * k_s) << "max kinetic energy after the release: sudden " << k_s << " J/m, wall " << k_w << " J/m";
  EXPECT_LT(sudden.balance_error, 1e-3);
  EXPECT_LT(wall.balance_error, 1e-3);
  // The face has come out (its elastic recovery) and stopped short of the wall, which went on.
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const Constraints bc = make_platens(mesh, cs);
  const StateSnapshot st = read_state(dir + "/final_state.h5");
  const double travel = v_wall * (wall.time - wall.release.time);
  int out = 0, inner = 0;
  double most = 0.0;
  for (int n : bc.right) {
    if (std::find(bc.top.begin(), bc.top.end(), n) != bc.top.end() ||
        std::find(bc.bottom.begin(), bc.bottom.end(), n) != bc.bottom.end())
      continue;
    ++inner;
    out += st.x[n] > mesh.x[n] + 1e-9;
    most = std::max(most, st.x[n] - mesh.x[n]);
  }
  EXPECT_EQ(out, inner);
  EXPECT_LT(most, 0.6 * travel) << "face out by " << most * 1e3 << " mm, the wall by " << travel * 1e3 << " mm";
}

// loading.approach_velocity_m_s: the platen moves at the approach speed until the axial stress
// first reaches approach_stress_MPa, then slows linearly to the loading speed over ramp_time_s.
// An elastic specimen (no ruptures), 0.2 m/s to 30 MPa, then 0.05 m/s: the sampled strain rate
// is each speed's to rounding, the approach ends at the first sample at or over 30 MPa, the
// strain reached is the integral of the speed schedule (both ramps), and the stress at the end
// is the one loaded at 0.05 m/s throughout.
TEST(Protocols, TheApproachLoadsFastToItsStressThenAtTheLoadingSpeed) {
  CaseSpec cs = homogeneous(TestKind::uniaxial_compression);
  cs.material.eps_r = 1.0;
  cs.material.eps_theta = 1.0;
  cs.platen_velocity = 0.05;
  cs.ramp_time = 2e-5;
  cs.stop_strain = 0.006;
  const RunResult plain = run_case(cs, RunOptions{});
  cs.approach_velocity = 0.2;
  cs.approach_stress = 30e6;
  const RunResult r = run_case(cs, RunOptions{});
  ASSERT_FALSE(plain.blew_up || r.blew_up) << plain.diagnosis << r.diagnosis;
  ASSERT_TRUE(r.approach.done);
  EXPECT_EQ(r.approach.broken_bonds, 0);
  const double H = cs.height, ta = r.approach.time, ramp = cs.ramp_time;
  int before = 0, after = 0;
  bool seen = false;
  for (std::size_t i = 1; i < r.series.size(); ++i) {
    const SeriesRow &a = r.series[i - 1], &b = r.series[i];
    if (!seen && b.stress >= cs.approach_stress) {
      seen = true;
      EXPECT_EQ(b.stress, r.approach.stress) << "the approach ends at the first sample over its stress";
      EXPECT_EQ(b.strain, r.approach.strain);
    }
    const double rate = (b.strain - a.strain) / (b.time - a.time) * H;  // m/s
    if (a.time > ramp && b.time < ta) {
      EXPECT_NEAR(rate, 0.2, 1e-9 * 0.2) << "row " << i;
      ++before;
    } else if (a.time > ta + ramp) {
      EXPECT_NEAR(rate, 0.05, 1e-9 * 0.05) << "row " << i;
      ++after;
    }
  }
  EXPECT_TRUE(seen);
  EXPECT_GT(before, 10);
  EXPECT_GT(after, 10);
  // The integral of the schedule: the start's ramp to 0.2 m/s loses 0.2 ramp / 2 of travel, the
  // slow-down gains (0.2 − 0.05) ramp / 2 over 0.05 m/s; the midpoint steps are exact on each
  // linear piece, so only a step over a kink differs, by less than 0.2 m/s x dt.
  const double t_end = r.series.back().time;
  const double travel = 0.2 * (ta - ramp / 2) + 0.05 * (t_end - ta) + (0.2 - 0.05) * ramp / 2;
  EXPECT_NEAR(r.series.back().strain * H, travel, 2 * 0.2 * r.dt);
  EXPECT_LT(r.steps, plain.steps);  // measured: 21,601 against 28,051 (the approach covers 30 % of the strain)
  // The same elastic state at the end: the approach's dynamic part has died out. Measured: 101.1684
  // against 101.1577 MPa (1.1e-4); the tolerance is 5 times that.
  EXPECT_NEAR(r.series.back().stress / plain.series.back().stress, 1.0, 5e-4)
      << r.series.back().stress * 1e-6 << " against " << plain.series.back().stress * 1e-6 << " MPa";
}

TEST(Protocols, GraniteSfutBurstsAndClosesItsEnergyBalance) {
  // The paper's SFUT on a small granite specimen (30 x 60 mm at 1 mm): a whole run through
  // release, failure and flight. Reference UCS low enough to release early.
  const CaseSpec cs = load_case(kPaper + "sfut.toml",
                                {"geometry.height_mm=60", "geometry.thickness_mm=30", "loading.platen_velocity_m_s=0.2",
                                 "sfut.reference_ucs_MPa=40", "sfut.after_failure_time_s=5e-4",
                                 "output.progress=false", "output.sample_every=100"});
  const RunResult r = run_case(cs, RunOptions{});
  ASSERT_FALSE(r.blew_up) << r.diagnosis;
  ASSERT_TRUE(r.release.done);
  EXPECT_LT(r.balance_error, 0.02);
  EXPECT_GT(r.series.back().broken_bonds, 0);
  EXPECT_EQ(r.series.back().phase, Phase::flight) << r.stop_reason;
  // What flies is explained by the energy within its reach at the release (docs/model.md, "The
  // energy of what flies"): no fragment carries more; single-node debris may (they are whipped
  // by their last bonds) and are counted apart.
  ASSERT_TRUE(r.flying);
  ASSERT_GT(r.flying->pieces.size(), 0u);  // two fragments fly here (12 and 14 nodes, 1.8–2.4 m/s)
  EXPECT_EQ(r.flying->unexplained_fragments, 0) << r.flying->pieces.size() << " pieces, max ratio "
                                                << r.flying->max_ratio;
}
