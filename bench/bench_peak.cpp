// The cost of taking the peak stress at every step on the device (Engine::track_peak: one
// single-item kernel after each force computation, docs/model.md) against the step without it,
// in the same process, on the paper's lab specimen (100 × 50 mm) and the SFUT specimen (150 ×
// 60 mm), the paper's feldspar, 1 thread (OMP_NUM_THREADS as set). Best of 3 blocks of steps,
// alternating with and without, so drifts of the machine's load hit both alike.
//
//   bench_peak [--size-mm 1.0] [--steps 2000]
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_util.hpp"
#include "host/model/model.hpp"
#include "host/run/protocol.hpp"
#include "host/model/stable_dt.hpp"
#include "kernels/engine.hpp"

using namespace gbdvib;
using gbdvib::bench::Clock;
using gbdvib::bench::since;

int main(int argc, char** argv) {
  double size_mm = 1.0;
  int steps = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--size-mm") size_mm = std::atof(argv[i + 1]);
    else if (a == "--steps") steps = std::atoi(argv[i + 1]);
    else { std::fprintf(stderr, "bench_peak: unknown option %s\n", a.c_str()); return 2; }
  }
  Kokkos::ScopeGuard guard(argc, argv);
  std::printf("bench_peak: the step with and without track_peak, %d steps a block, best of 3, %d thread(s)\n", steps,
              Kokkos::DefaultExecutionSpace().concurrency());
  std::printf("%-22s %9s %14s %14s %10s %12s\n", "specimen", "cells", "step s (no)", "step s (peak)", "ratio",
              "peak us/step");
  for (const auto& [name, W, H] : {std::tuple<const char*, double, double>{"lab 100 x 50 mm", 0.050, 0.100},
                                   {"SFUT 150 x 60 mm", 0.060, 0.150}}) {
    const Mesh mesh = mesh_rectangle(W, H, size_mm * 1e-3, CellShape::triangle);
    Material feldspar;
    const HostModel model = build_model(mesh, {feldspar}, std::vector<std::uint8_t>(mesh.num_cells(), 0));
    CaseSpec cs;
    const Constraints bc = make_platens(mesh, cs);
    EngineOptions o;
    o.dt = stable_dt(model, 0.9);
    o.damping = 0.7;
    auto e = make_engine(model, bc, o);
    double best[2] = {1e300, 1e300};
    for (int rep = 0; rep < 3; ++rep)
      for (int with = 0; with < 2; ++with) {
        Kokkos::fence();
        const auto t0 = Clock::now();
        for (int s = 0; s < steps; ++s) {
          e->compute_forces();
          if (with) e->track_peak(0.5 / W, 1e-6 * s);
          e->advance(1.0);
        }
        Kokkos::fence();
        best[with] = std::min(best[with], since(t0) / steps);
      }
    std::printf("%-22s %9zu %14.4g %14.4g %10.4f %12.3f\n", name, model.num_cells(), best[0], best[1], best[1] / best[0],
                1e6 * (best[1] - best[0]));
  }
  return 0;
}
