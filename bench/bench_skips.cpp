// What each skip buys: the same run with a skip on and off, its time-loop wall time, and
// whether the two final states are bitwise identical (state digests). Skips: no angle kernel
// where every λ = 0; no contact criterion in grain cells (and none at all in a homogeneous
// case); no crack-face arithmetic before the first rupture.
//
//   bench_skips [--size-mm 0.5]
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "host/case_file.hpp"
#include "host/run.hpp"

using namespace gbdvib;

namespace {

struct Row {
  const char* scene;
  const char* skip;
  double on_s, off_s;
  bool identical;
  long long steps;
  std::size_t cells;
};

Row compare(const char* scene, const char* skip, const CaseSpec& cs, RunOptions off) {
  const RunResult a = run_case(cs, RunOptions{});
  const RunResult b = run_case(cs, off);
  return {scene, skip, a.loop_wall_s, b.loop_wall_s, a.state_digest == b.state_digest && a.steps == b.steps,
          a.steps, a.cells};
}

}  // namespace

int main(int argc, char** argv) {
  double size_mm = 0.5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size-mm" && i + 1 < argc) size_mm = std::atof(argv[++i]);
    else { std::fprintf(stderr, "usage: bench_skips [--size-mm MM]\n"); return 2; }
  }
  Kokkos::ScopeGuard guard(argc, argv);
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
                           load("ucs_homogeneous.toml", {"material.mu=0.25"}), off));
  }
  {
    RunOptions off;
    off.skip_interfaces = false;
    rows.push_back(compare("homogeneous UCS", "contact criterion", load("ucs_homogeneous.toml", {}), off));
    rows.push_back(compare("granite UCS", "contact criterion in grain cells", load("ucs_granite.toml", {}), off));
  }
  {
    RunOptions off;
    off.skip_crack_faces = false;
    rows.push_back(compare("homogeneous UCS", "crack faces before first rupture", load("ucs_homogeneous.toml", {}), off));
    rows.push_back(compare("granite UCS", "crack faces before first rupture", load("ucs_granite.toml", {}), off));
  }
  std::printf("bench_skips: each run with the skip on, then off (40 x 20 mm at %.3g mm)\n", size_mm);
  std::printf("%-44s %-34s %8s %10s %10s %7s %10s\n", "scene", "skipped", "cells", "on (s)", "off (s)", "gain", "identical");
  for (const Row& r : rows)
    std::printf("%-44s %-34s %8zu %10.3f %10.3f %6.2fx %10s\n", r.scene, r.skip, r.cells, r.on_s, r.off_s,
                r.off_s / r.on_s, r.identical ? "yes" : "NO");
  for (const Row& r : rows)
    if (!r.identical) return 1;
  return 0;
}
