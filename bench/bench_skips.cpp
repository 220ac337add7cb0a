// What each skip buys: the same run with a skip on and off, its time-loop wall time, and
// whether the two results are bitwise identical (final state digests; for the sampling skip
// also the time-series rows both runs have). On and off runs are interleaved, --repeats
// times, and the best time of each kept. Skips measured:
//  - no angle kernel where every λ = 0 (μ = 0.25);
//  - no contact criterion (grain-boundary kernel) in grain cells, none at all without grains;
//  - no crack-face arithmetic in a cell without a ruptured bond (before the first rupture: none);
//  - the nonlocal average where the screen clears it (kernels/nonlocal_screen.hpp), on the fifth
//    calibration's granite in tension and compression (40 × 20 mm, its 0.05 m/s);
//  - reductions only at sampling steps (output.sample_every 200 against 1);
//  - held nodes in their own kernel, out of the free-node integrator (against every node
//    through the held-node kernel with its mask branch: Engine-level, same loading).
// Not switchable, and so not measured: no damping arithmetic when α = 0 (a template branch of
// the free-node kernel). Not built: compacted broken-bond lists. Writes skips.csv.
//
//   bench_skips [--size-mm 0.5] [--repeats 1] [--out bench/results]
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

#include "bench_util.hpp"
#include "host/case/case_file.hpp"
#include "host/model/grain_model.hpp"
#include "host/run/protocol.hpp"
#include "host/run/run.hpp"
#include "host/model/stable_dt.hpp"
#include "kernels/engine.hpp"

using namespace gbdvib;
namespace bu = gbdvib::bench;

namespace {

struct Row {
  Row(std::string sc, std::string sk) : scene(std::move(sc)), skip(std::move(sk)) {}
  std::string scene, skip;
  double on_s = 1e30, off_s = 1e30;
  bool identical = true;
  long long steps = 0;
  std::size_t cells = 0;
  std::string note;
  double screen_share = -1;  // the on run's nonlocal averages over its interface cell-steps (−1: no screen)
};

// Field-by-field bitwise comparison of two time-series rows.
bool same_row(const SeriesRow& a, const SeriesRow& b) {
  auto eq = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return eq(a.time, b.time) && eq(a.strain, b.strain) && eq(a.stress, b.stress) && a.broken_bonds == b.broken_bonds &&
         a.broken_angles == b.broken_angles && eq(a.U, b.U) && eq(a.K, b.K) && eq(a.W, b.W) && eq(a.D, b.D) &&
         eq(a.R, b.R) && a.intra_tensile == b.intra_tensile && a.intra_shear == b.intra_shear &&
         a.inter_tensile == b.inter_tensile && a.inter_shear == b.inter_shear && a.phase == b.phase &&
         a.broken_cells == b.broken_cells && a.ejected_fragments == b.ejected_fragments &&
         eq(a.ejected_mass, b.ejected_mass) && eq(a.ejected_kinetic_energy, b.ejected_kinetic_energy);
}

// A skip switched through RunOptions: identical when the digests, step counts and every row match.
Row compare(const std::string& scene, const std::string& skip, const CaseSpec& cs, const RunOptions& off,
            int repeats) {
  Row row{scene, skip};
  for (int k = 0; k < repeats; ++k) {
    const RunResult a = run_case(cs, RunOptions{});
    const RunResult b = run_case(cs, off);
    row.on_s = std::min(row.on_s, a.loop_wall_s);
    row.off_s = std::min(row.off_s, b.loop_wall_s);
    bool same = a.state_digest == b.state_digest && a.steps == b.steps && a.series.size() == b.series.size();
    for (std::size_t i = 0; same && i < a.series.size(); ++i) same = same_row(a.series[i], b.series[i]);
    row.identical = row.identical && same;
    row.steps = a.steps;
    row.cells = a.cells;
    if (a.nonlocal_cell_passes > 0) row.screen_share = double(a.nonlocal_averages) / double(a.nonlocal_cell_passes);
  }
  return row;
}

// Reductions only at sampling steps: the case with sample_every 200 (on) and 1 (off), ended by
// a step count (the end criteria are checked at samples only, so they would end the two runs
// at different steps): the final digests must agree, and so must the rows both runs have.
Row compare_sampling(const std::string& scene, CaseSpec cs, long long steps, int repeats) {
  Row row{scene, "reductions between samples (every 200 vs 1)"};
  cs.stop_steps = steps;
  cs.stop_post_peak_fraction = 1e-9;
  cs.stop_strain = 0.5;
  CaseSpec every = cs;
  every.sample_every = 1;
  cs.sample_every = 200;
  std::size_t common = 0;
  for (int k = 0; k < repeats; ++k) {
    const RunResult a = run_case(cs, RunOptions{});
    const RunResult b = run_case(every, RunOptions{});
    row.on_s = std::min(row.on_s, a.loop_wall_s);
    row.off_s = std::min(row.off_s, b.loop_wall_s);
    bool same = a.state_digest == b.state_digest && a.steps == b.steps && b.series.size() == std::size_t(steps + 1);
    common = 0;
    for (std::size_t i = 0; same && i < a.series.size(); ++i) {
      const long long step = std::min<long long>(200 * (long long)i, steps);
      same = same_row(a.series[i], b.series[step]);
      ++common;
    }
    row.identical = row.identical && same;
    row.steps = a.steps;
    row.cells = a.cells;
  }
  row.note = std::to_string(common) + " common rows compared field by field";
  return row;
}


// Held nodes in their own kernel: the UCS loading through the Engine for `steps` steps, with the
// platens' constraints as built (free nodes in the free-node kernel), against the same
// constraints where every node is listed as held, the free ones with an empty mask, so that
// one kernel with the mask branch moves every node.
Row compare_held(const std::string& scene, const CaseSpec& cs, long long steps, int repeats) {
  Row row{scene, "free nodes out of the held-node kernel"};
  const Mesh mesh = mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape);
  const GrainModel gm = build_case_model(cs, mesh);
  const HostModel& m = gm.model;
  const Constraints bc = make_platens(mesh, cs);
  Constraints all = bc;
  std::vector<int> slot(m.num_nodes(), -1);
  for (std::size_t k = 0; k < bc.held.size(); ++k) slot[bc.held[k]] = int(k);
  all.held.clear();
  all.mask.clear();
  all.vx.clear();
  all.vy.clear();
  all.platen_mask.clear();
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    const int k = slot[n];
    all.held.push_back(int(n));
    all.mask.push_back(k >= 0 ? bc.mask[k] : 0);
    all.vx.push_back(k >= 0 ? bc.vx[k] : 0.0);
    all.vy.push_back(k >= 0 ? bc.vy[k] : 0.0);
    all.platen_mask.push_back(k >= 0 ? bc.platen_mask[k] : 0);
  }
  EngineOptions o;
  o.dt = cs.safety_factor * stable_dt(m, 1.0);
  o.damping = cs.damping;
  o.contact = contact_law(cs.grain_boundary);
  auto run = [&](const Constraints& c, std::string& dig) {
    auto e = make_engine(m, c, o);
    const auto t0 = bu::Clock::now();
    for (long long s = 0; s < steps; ++s) {
      e->compute_forces();
      if (s % cs.sample_every == 0) e->advance_sampled(1.0);
      else e->advance(1.0);
    }
    Kokkos::fence();
    const double t = bu::since(t0);
    dig = state_digest(e->current_state(steps, 0.0));
    return t;
  };
  for (int k = 0; k < repeats; ++k) {
    std::string da, db;
    row.on_s = std::min(row.on_s, run(bc, da));
    row.off_s = std::min(row.off_s, run(all, db));
    row.identical = row.identical && da == db;
  }
  row.steps = steps;
  row.cells = m.num_cells();
  row.note = std::to_string(bc.held.size()) + " held of " + std::to_string(m.num_nodes()) + " nodes";
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  double size_mm = 0.5;
  int repeats = 1;
  std::string out = std::string(GBDVIB_SOURCE_DIR) + "/bench/results";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size-mm" && i + 1 < argc) size_mm = std::atof(argv[++i]);
    else if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_skips [--size-mm MM] [--repeats N] [--out DIR]\n");
      return 2;
    }
  }
  Kokkos::ScopeGuard guard(argc, argv);
  const std::string load0 = bu::load_average();
  const std::string src = GBDVIB_SOURCE_DIR;
  const std::vector<std::string> small = {"geometry.height_mm=40", "geometry.thickness_mm=20",
                                          "mesh.size_mm=" + std::to_string(size_mm), "output.progress=false"};
  auto load = [&](const std::string& file, std::vector<std::string> extra) {
    std::vector<std::string> sets = small;
    sets.insert(sets.end(), extra.begin(), extra.end());
    return load_case(src + "/cases/" + file, sets);
  };
  std::vector<Row> rows;
  {
    RunOptions off;
    off.skip_angles = false;
    rows.push_back(compare("homogeneous UCS, mu 0.25 (every lambda 0)", "angle kernel",
                           load("ucs_homogeneous.toml", {"material.mu=0.25"}), off, repeats));
  }
  {
    RunOptions off;
    off.skip_interfaces = false;
    rows.push_back(compare("homogeneous UCS", "contact criterion (no grains)", load("ucs_homogeneous.toml", {}), off,
                           repeats));
    rows.push_back(compare("granite UCS", "contact criterion in grain cells", load("ucs_granite.toml", {}), off,
                           repeats));
  }
  {
    RunOptions off;
    off.skip_crack_faces = false;
    rows.push_back(compare("homogeneous UCS", "crack faces before first rupture", load("ucs_homogeneous.toml", {}), off,
                           repeats));
    rows.push_back(compare("granite UCS", "crack faces before first rupture", load("ucs_granite.toml", {}), off,
                           repeats));
  }
  {
    // the fifth calibration's granite: its tensile criterion reads the average over the intact
    // interface cells within 2 mm, screened (kernels/nonlocal_screen.hpp) against taken everywhere
    RunOptions off;
    off.nonlocal_refresh_steps = 0;
    for (const char* test : {"tension", "ucs"}) {
      Row r = compare(std::string("calibrated granite ") + test + " (nonlocal, 0.05 m/s)", "nonlocal average where screened",
                      load(std::string("paper/calibrated_intact/") + test + ".toml", {"output.pictures=false"}), off,
                      repeats);
      char note[96];
      std::snprintf(note, sizeof note, "averages taken in %.3g %% of interface cell-steps", 100.0 * r.screen_share);
      r.note = note;
      rows.push_back(r);
    }
  }
  rows.push_back(compare_sampling("granite UCS, 4000 steps", load("ucs_granite.toml", {}), 4000, repeats));
  rows.push_back(compare_held("homogeneous UCS, 4000 steps", load("ucs_homogeneous.toml", {}), 4000, repeats));
  rows.push_back(compare_held("granite UCS, 4000 steps", load("ucs_granite.toml", {}), 4000, repeats));
  const std::string load1 = bu::load_average();
  bu::write_meta(out + "/skips_meta.json", bu::command_line(argc, argv),
                 std::to_string(Kokkos::DefaultExecutionSpace().concurrency()), load0, load1);

  std::printf("bench_skips: each run with the skip on, then off, interleaved, best of %d (40 x 20 mm at %.3g mm, %d "
              "thread(s))\n",
              repeats, size_mm, Kokkos::DefaultExecutionSpace().concurrency());
  std::printf("load average %s at start, %s at the end (1, 5, 15 min)\n", load0.c_str(), load1.c_str());
  std::printf("%-42s %-44s %8s %8s %10s %10s %7s %10s\n", "scene", "skipped", "cells", "steps", "on (s)", "off (s)",
              "gain", "identical");
  bu::Csv csv(out + "/skips.csv", {"scene", "skipped", "cells", "steps", "on_s", "off_s", "gain", "identical",
                                   "repeats", "note", "load_start", "load_end"});
  for (const Row& r : rows) {
    std::printf("%-42s %-44s %8zu %8lld %10.3f %10.3f %6.2fx %10s\n", r.scene.c_str(), r.skip.c_str(), r.cells,
                r.steps, r.on_s, r.off_s, r.off_s / r.on_s, r.identical ? "yes" : "NO");
    csv.add(r.scene).add(r.skip).add(r.cells).add(r.steps).add(r.on_s).add(r.off_s).add(r.off_s / r.on_s);
    csv.add(r.identical ? "yes" : "no").add(repeats).add(r.note).add(load0).add(load1).end_row();
  }
  std::printf("not switchable: no damping arithmetic when alpha = 0 (a template branch of the free-node kernel)\n");
  std::printf("not built: compacted broken-bond lists (broken bonds stay in their cells' masks)\n");
  for (const Row& r : rows)
    if (!r.identical) return 1;
  return 0;
}
