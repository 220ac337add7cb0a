// Throughput of the full time step (cell kernel + node kernels) on the paper's SFUT specimen,
// 150 × 60 mm at 0.25 mm (about 380k Delaunay triangles), for 1 and 2 threads and double/float, printed
// as cell-steps/s with ratios against the 1-thread double run, beside the machine's measured
// memory bandwidth (a triad). Each precision runs twice in the same process: the two kernels one
// after the other (compute_forces, advance: the per-kernel times) and the tiled step
// (Engine::step, kernels/fused_step.hpp, "-tiled" rows), from the same start for the same steps;
// "same bits" compares their final states. Kokkos fixes its thread count at start, so the parent
// process runs one child per thread count and gathers their lines into one table.
//
//   bench_step [--size-mm 0.25] [--steps 400] [--threads 1,2] [--shape triangle|quad] [--mu 0.2] [--tile-cells 2048]
#include <sys/wait.h>
#include <unistd.h>

#include <Kokkos_Core.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "host/model/model.hpp"
#include "host/run/protocol.hpp"
#include "host/run/run.hpp"
#include "host/model/stable_dt.hpp"
#include "kernels/engine.hpp"
#include "bench_util.hpp"
#include "triad.hpp"

using namespace gbdvib;
using gbdvib::bench::Clock;
using gbdvib::bench::since;
using gbdvib::bench::triad_gb_s;

namespace {

struct Args {
  double size_mm = 0.25;
  int steps = 400;
  std::string threads = "1,2";
  CellShape shape = CellShape::triangle;
  double mu = 0.2;  // 0.25 makes every λ zero: the angle kernel is skipped
  int tile_cells = EngineOptions{}.tile_cells;  // the tiled step's tile size (cells)
};

int child(const Args& args) {
  Kokkos::ScopeGuard guard;
  const int threads = Kokkos::DefaultExecutionSpace().concurrency();
  const Mesh mesh = mesh_rectangle(0.060, 0.150, args.size_mm * 1e-3, args.shape);
  Material feldspar;  // the paper's feldspar: λ > 0, so the angle kernel runs
  feldspar.mu = args.mu;
  const HostModel model = build_model(mesh, {feldspar}, std::vector<std::uint8_t>(mesh.num_cells(), 0));
  CaseSpec cs;
  cs.platens = Platens::rough;
  const Constraints bc = make_platens(mesh, cs);
  const double bw = triad_gb_s();
  for (Precision p : {Precision::f64, Precision::f32}) {
    EngineOptions o;
    o.dt = stable_dt(model, 0.9);
    o.damping = 0.7;
    o.precision = p;
    o.fuse_step = false;
    auto e = make_engine(model, bc, o);
    o.fuse_step = true;
    o.tile_cells = args.tile_cells;
    auto tiled = make_engine(model, bc, o);
    for (int s = 0; s < 20; ++s) {  // warm-up: first touch, caches
      e->compute_forces();
      e->advance(1.0);
      tiled->step(1.0);
    }
    Kokkos::fence();
    double t_cell = 0, t_node = 0;
    const auto t0 = Clock::now();
    for (int s = 0; s < args.steps; ++s) {
      const auto a = Clock::now();
      e->compute_forces();
      Kokkos::fence();
      const auto b = Clock::now();
      e->advance(1.0);
      Kokkos::fence();
      t_cell += std::chrono::duration<double>(b - a).count();
      t_node += since(b);
    }
    const double wall = since(t0);
    const char* prec = p == Precision::f64 ? "double" : "float";
    std::printf("RESULT %d %s %zu %zu %d %.6f %.6f %.6f %.3f -1\n", threads, prec, model.num_cells(),
                model.num_nodes(), args.steps, wall, t_cell, t_node, bw);
    const auto t1 = Clock::now();
    for (int s = 0; s < args.steps; ++s) tiled->step(1.0);
    Kokkos::fence();
    const double wall_tiled = since(t1);
    const bool same = state_digest(e->current_state(0, 0.0)) == state_digest(tiled->current_state(0, 0.0));
    std::printf("RESULT %d %s-tiled %zu %zu %d %.6f 0 0 %.3f %d\n", threads, prec, model.num_cells(),
                model.num_nodes(), args.steps, wall_tiled, bw, same ? 1 : 0);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  bool is_child = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "bench_step: %s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--size-mm") args.size_mm = std::atof(next().c_str());
    else if (a == "--steps") args.steps = std::atoi(next().c_str());
    else if (a == "--threads") args.threads = next();
    else if (a == "--shape") args.shape = next() == "quad" ? CellShape::quad : CellShape::triangle;
    else if (a == "--mu") args.mu = std::atof(next().c_str());
    else if (a == "--tile-cells") args.tile_cells = std::atoi(next().c_str());
    else if (a == "--child") is_child = true;
    else { std::fprintf(stderr, "bench_step: unknown option %s\n", a.c_str()); return 2; }
  }
  if (args.size_mm <= 0 || args.steps <= 0 || args.tile_cells <= 0) {
    std::fprintf(stderr, "bench_step: --size-mm, --steps and --tile-cells must be > 0\n");
    return 2;
  }
  if (is_child) return child(args);

  std::printf("bench_step: full time step on the SFUT specimen 150 x 60 mm at %.3g mm (%s, mu %.3g%s), %d timed steps, "
              "tiles of %d cells\n",
              args.size_mm, args.shape == CellShape::quad ? "quads" : "triangles", args.mu,
              args.mu == 0.25 ? ": no angle kernel" : "", args.steps, args.tile_cells);
  struct Row { int threads; std::string prec; double cells, nodes, steps, wall, t_cell, t_node, bw; int same; };
  std::vector<Row> rows;
  const std::string child_args = "--size-mm " + std::to_string(args.size_mm) + " --steps " +
                                 std::to_string(args.steps) +
                                 (args.shape == CellShape::quad ? " --shape quad" : "") + " --mu " + std::to_string(args.mu) +
                                 " --tile-cells " + std::to_string(args.tile_cells);
  const bool ok = bench::run_children(argv[0], bench::int_list(args.threads), child_args, [&](int, const std::string& line) {
    Row r;
    char prec[24];
    if (std::sscanf(line.c_str(), "RESULT %d %23s %lf %lf %lf %lf %lf %lf %lf %d", &r.threads, prec, &r.cells,
                    &r.nodes, &r.steps, &r.wall, &r.t_cell, &r.t_node, &r.bw, &r.same) == 10) {
      r.prec = prec;
      rows.push_back(r);
    }
  });
  if (!ok) return 1;
  if (rows.empty()) return 1;
  const double base = rows[0].cells * rows[0].steps / rows[0].wall;
  // Bytes moved per cell-step, double, triangles (each array element counted once per step;
  // node data shared by ~2 cells per node): the cell kernel reads 3 node ids, 3 (l0, A),
  // 3 (θ0, λ), materials and the rupture mask, and writes 3 force slots; the node kernel reads
  // the slots and the CSR, and reads/writes x, v and the damping account.
  std::printf("cells %.0f, nodes %.0f; triad bandwidth %.1f GB/s (%d thread%s)\n", rows[0].cells, rows[0].nodes,
              rows[0].bw, rows[0].threads, rows[0].threads > 1 ? "s" : "");
  std::printf("%-8s %-13s %14s %10s %12s %12s %9s %12s %10s\n", "threads", "real", "cell-steps/s", "vs 1t dbl",
              "cell kern s", "node kern s", "ns/cell", "GB/s eff.", "same bits");
  for (const Row& r : rows) {
    const double cps = r.cells * r.steps / r.wall;
    const int nper = args.shape == CellShape::quad ? 4 : 3, nb = nper * (nper - 1) / 2, na = nb * (nper - 2);
    const double rb = r.prec.rfind("double", 0) == 0 ? 8 : 4;
    const double bytes_cell = 4 * nper + 2 * rb * nb + 2 * rb * na + nb + na + 4 + 2 * 2 * rb * nper;
    const double bytes_node = 4 + 8 + 4 * 2 + 4 * 6 + 32 + 32 + 16;  // ids, mass, CSR, slot ids, x, v, damping
    const double bytes = bytes_cell + bytes_node * r.nodes / r.cells;
    const bool tiled = r.same >= 0;
    char tc[16] = "-", tn[16] = "-";
    if (!tiled) {
      std::snprintf(tc, sizeof tc, "%.4f", r.t_cell);
      std::snprintf(tn, sizeof tn, "%.4f", r.t_node);
    }
    std::printf("%-8d %-13s %14.4g %10.3f %12s %12s %9.2f %12.2f %10s\n", r.threads, r.prec.c_str(), cps, cps / base,
                tc, tn, 1e9 / cps, bytes * cps * 1e-9, tiled ? (r.same ? "yes" : "NO") : "");
  }
  std::printf("(GB/s eff.: estimated bytes per cell-step x cell-steps/s, to compare with the triad)\n");
  return 0;
}
