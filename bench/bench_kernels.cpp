// Throughput of each kernel against its bound: cell-steps/s of the full step and of the cell
// kernel (Engine::compute_forces), the node update (advance), the tiled step (Engine::step, both
// in one pass: kernels/fused_step.hpp) and the sampled reductions (advance_sampled − advance), at
// 1 and 2 threads (one child process per thread count), on the SFUT specimen 150 × 60 mm at three
// mesh sizes spanning 100× in cells (~38k, ~380k, ~3.8M Delaunay triangles), so that the cost per
// cell can be seen to stay flat or not. Beside them: the bytes
// and flops per cell counted from kernels/cell_forces.hpp and kernels/node_update.hpp
// (triangles, double, angles on, intact cells, no interfaces or crack faces: the scene of the
// run), the measured memory bandwidth (bench/triad.hpp) and FMA throughput, and where each
// kernel stands. Writes kernels.csv.
//
//   bench_kernels [--sizes 0.79,0.25,0.079] [--threads 1,2] [--cell-steps 3e7] [--out bench/results]
#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "host/model/model.hpp"
#include "host/run/protocol.hpp"
#include "host/model/stable_dt.hpp"
#include "kernels/compat.hpp"
#include "kernels/engine.hpp"
#include "triad.hpp"

using namespace gbdvib;
namespace bu = gbdvib::bench;

namespace {

// Counted per triangle cell (N = 3: 3 bonds, 3 angles), double, every bond and angle intact.
// Bytes: each array element once per step (compulsory traffic); node data shared between
// cells is counted once per node, i.e. scaled by nodes/cells.
struct Counts {
  // cell kernel: node ids 12, broken mask 4, per bond l0, A, e0x, e0y (4 × 8) + bond_mat 1,
  // per angle λ 8 + angle_mat 1, force slots written 3 × 2 × 8 = 48; x, y 16 per node.
  static double cell_bytes(double nodes_per_cell) { return 12 + 4 + 3 * 33 + 3 * 9 + 48 + 16 * nodes_per_cell; }
  // per bond: differences 2, r² 3, 1/√ 2 (sqrt, div), rotation 22 (S, C 8; series 14),
  // r, stretch 2, ½ A s² 3, f_n 1, ε_r l0 1, f/r 1 = 37; per angle: d 1, ½ λ d² 3, m 1,
  // G ± 2 = 7; pass 3 per bond: g 2, q 6, node sums 4 = 12.
  static constexpr double cell_flops = 3 * 37 + 3 * 7 + 3 * 12;
  // node update per free node: free-node id 4, slot_ptr 4, slot ids 4 and slot forces 2 × 8
  // per slot, mass 8, x, y, vx, vy read and written 64, damping account read and written 16.
  static double node_bytes(double slots_per_node) { return 4 + 4 + 20 * slots_per_node + 8 + 64 + 16; }
  // gather 2 per slot, dt/m 1, per component: damping 2, v 3, dissipation 5, x 2 (= 12), account 1
  static double node_flops(double slots_per_node) { return 2 * slots_per_node + 1 + 2 * 12 + 1; }
  // sampled step, on top of the plain step: the cell kernel in energy mode (the cell kernel's
  // reads, no slot writes; per-cell energy written 8), three per-cell sums 24, three rupture
  // counts over broken and iface 24; per node: ke and ke_half written 16, three node sums 24.
  static double sampled_bytes(double nodes_per_cell) {
    return cell_bytes(nodes_per_cell) - 48 + 8 + 24 + 24 + 40 * nodes_per_cell;
  }
  // energy mode per bond: differences 2, r² 3, 1/√ 2, rotation 22, r, stretch 2, ½ A s² 3 = 34;
  // per angle: d 1, ½ λ d² 3 = 4; three cell sums 3; per node: ke, ke_half 8, three sums 3.
  static double sampled_flops(double nodes_per_cell) { return 3 * 34 + 3 * 4 + 3 + 11 * nodes_per_cell; }
};

// FMA throughput (GFLOP/s, 2 flops per FMA): `lanes` independent chains per work item, which
// the compiler vectorizes as it can (here it does not: scalar FMAs, like the cell kernel's);
// 64 chains keep every FMA pipe busy (the scalar peak), 1 chain waits on the FMA latency.
template <int lanes>
double fma_gflops() {
  const int n = 1 << 14, iters = 2048 * 8 / lanes + 64;
  Kokkos::View<double*> out("fma_out", n);
  double best = 1e30;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = bu::Clock::now();
    Kokkos::parallel_for(
        "fma_peak", n, KOKKOS_LAMBDA(const int i) {
          double acc[lanes];
          for (int k = 0; k < lanes; ++k) acc[k] = 1e-3 * (i + k);
          for (int it = 0; it < iters; ++it)
            for (int k = 0; k < lanes; ++k) acc[k] = km::fma(acc[k], 0.999999, 1e-7);
          double s = 0;
          for (int k = 0; k < lanes; ++k) s += acc[k];
          out(i) = s;
        });
    Kokkos::fence();
    best = std::min(best, bu::since(t0));
  }
  return 2.0 * n * double(iters) * lanes / best * 1e-9;  // 2 flops per FMA
}

int child(const std::vector<double>& sizes, double cell_steps) {
  Kokkos::ScopeGuard guard;
  const int threads = Kokkos::DefaultExecutionSpace().concurrency();
  const double bw = bu::triad_gb_s();
  const double f1 = fma_gflops<1>(), f8 = fma_gflops<64>();
  for (double h : sizes) {
    const Mesh mesh = mesh_rectangle(0.060, 0.150, h * 1e-3, CellShape::triangle);
    Material feldspar;  // λ > 0: the angle kernel runs
    const HostModel model = build_model(mesh, {feldspar}, std::vector<std::uint8_t>(mesh.num_cells(), 0));
    CaseSpec cs;
    cs.platens = Platens::rough;
    const Constraints bc = make_platens(mesh, cs);
    EngineOptions o;
    o.dt = stable_dt(model, 0.9);
    o.damping = 0.7;
    auto e = make_engine(model, bc, o);
    for (int s = 0; s < 20; ++s) {  // warm-up: first touch, caches
      e->compute_forces();
      e->advance(1.0);
    }
    Kokkos::fence();
    const int steps = std::max(20, int(cell_steps / double(model.num_cells())));
    const int samples = std::max(5, steps / 20);
    double t_cell = 0, t_node = 0, t_sampled = 0;
    for (int s = 0; s < steps; ++s) {
      const auto a = bu::Clock::now();
      e->compute_forces();
      Kokkos::fence();
      const auto b = bu::Clock::now();
      e->advance(1.0);
      Kokkos::fence();
      t_cell += std::chrono::duration<double>(b - a).count();
      t_node += bu::since(b);
    }
    // The tiled step (Engine::step, kernels/fused_step.hpp): what a run takes between samples.
    double t_tiled = 0;
    {
      const auto a = bu::Clock::now();
      for (int s = 0; s < steps; ++s) e->step(1.0);
      Kokkos::fence();
      t_tiled = bu::since(a);
    }
    for (int s = 0; s < samples; ++s) {
      e->compute_forces();
      Kokkos::fence();
      const auto b = bu::Clock::now();
      e->advance_sampled(1.0);
      Kokkos::fence();
      t_sampled += bu::since(b);
    }
    std::printf("RESULT %d %.4f %zu %zu %zu %d %d %.6e %.6e %.6e %.3f %.3f %.3f %.6e\n", threads, h, model.num_cells(),
                model.num_nodes(), model.num_slots(), steps, samples, t_cell / steps, t_node / steps,
                t_sampled / samples, bw, f1, f8, t_tiled / steps);
    std::fflush(stdout);
  }
  return 0;
}

struct Result {
  int threads;
  double h, cells, nodes, slots;
  int steps, samples;
  double t_cell, t_node, t_sampled, bw, f1, f8;  // s per step; GB/s; GFLOP/s
  double t_tiled;                                // s per step
};

}  // namespace

int main(int argc, char** argv) {
  std::string sizes = "0.79,0.25,0.079", threads = "1,2", out = std::string(GBDVIB_SOURCE_DIR) + "/bench/results";
  double cell_steps = 3e7;
  bool is_child = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc) sizes = argv[++i];
    else if (a == "--threads" && i + 1 < argc) threads = argv[++i];
    else if (a == "--cell-steps" && i + 1 < argc) cell_steps = std::atof(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--child") is_child = true;
    else {
      std::fprintf(stderr, "usage: bench_kernels [--sizes MM,...] [--threads 1,2] [--cell-steps N] [--out DIR]\n");
      return 2;
    }
  }
  std::vector<double> hs;
  {
    std::string cur;
    for (char c : sizes + ",")
      if (c == ',') {
        if (!cur.empty()) hs.push_back(std::atof(cur.c_str()));
        cur.clear();
      } else {
        cur += c;
      }
  }
  if (hs.empty() || cell_steps <= 0) {
    std::fprintf(stderr, "bench_kernels: --sizes and --cell-steps must be positive\n");
    return 2;
  }
  if (is_child) return child(hs, cell_steps);

  const std::string load0 = bu::load_average();
  std::printf("bench_kernels: 150 x 60 mm feldspar (triangles, double, damping 0.7, rough platens), %s\n",
              bu::cpu_model().c_str());
  std::printf("load average at start %s (1, 5, 15 min)\n", load0.c_str());
  std::vector<Result> rs;
  char cs_arg[32];
  std::snprintf(cs_arg, sizeof cs_arg, "%g", cell_steps);
  const bool ok = bu::run_children(argv[0], bu::int_list(threads),
                                   "--sizes " + sizes + " --cell-steps " + cs_arg, [&](int, const std::string& line) {
                                     Result r;
                                     if (std::sscanf(line.c_str(), "RESULT %d %lf %lf %lf %lf %d %d %lf %lf %lf %lf %lf %lf %lf",
                                                     &r.threads, &r.h, &r.cells, &r.nodes, &r.slots, &r.steps,
                                                     &r.samples, &r.t_cell, &r.t_node, &r.t_sampled, &r.bw, &r.f1,
                                                     &r.f8, &r.t_tiled) == 14)
                                       rs.push_back(r);
                                   });
  if (!ok || rs.empty()) return 1;
  const std::string load1 = bu::load_average();
  bu::write_meta(out + "/kernels_meta.json", bu::command_line(argc, argv), threads, load0, load1);

  bu::Csv csv(out + "/kernels.csv",
              {"threads", "mesh_mm", "cells", "nodes", "kernel", "s_per_step", "cell_steps_per_s", "ns_per_cell",
               "bytes_per_cell", "flops_per_cell", "GB_per_s", "GFLOP_per_s", "triad_GB_per_s", "fma_1chain_GFLOP_per_s",
               "fma_64chains_GFLOP_per_s", "pct_of_triad", "load_start", "load_end"});
  std::printf("%-3s %-7s %8s %-22s %12s %9s %8s %8s %8s %8s %7s\n", "thr", "mesh mm", "cells", "kernel", "cell-steps/s",
              "ns/cell", "B/cell", "flop/c", "GB/s", "GFLOP/s", "%triad");
  for (const Result& r : rs) {
    const double npc = r.nodes / r.cells, spn = r.slots / r.nodes;
    struct K {
      const char* name;
      double t, bytes, flops;
    };
    const double cell_b = Counts::cell_bytes(npc), node_b = Counts::node_bytes(spn) * npc;
    const double node_f = Counts::node_flops(spn) * npc;
    const std::vector<K> ks = {
        {"full step", r.t_cell + r.t_node, cell_b + node_b, Counts::cell_flops + node_f},
        {"cell kernel", r.t_cell, cell_b, Counts::cell_flops},
        {"node update", r.t_node, node_b, node_f},
        {"sampled extra", r.t_sampled - r.t_node, Counts::sampled_bytes(npc), Counts::sampled_flops(npc)},
        {"tiled step", r.t_tiled, cell_b + node_b, Counts::cell_flops + node_f},
        // as a run steps: 199 tiled steps, then a sampled one (the cell kernel, then advance_sampled)
        {"step, sample every 200", r.t_tiled + (r.t_cell + r.t_sampled - r.t_tiled) / 200.0,
         cell_b + node_b + Counts::sampled_bytes(npc) / 200, Counts::cell_flops + node_f + Counts::sampled_flops(npc) / 200}};
    for (const K& k : ks) {
      const double cps = r.cells / k.t, gbs = k.bytes * cps * 1e-9, gfl = k.flops * cps * 1e-9;
      std::printf("%-3d %-7.3g %8.0f %-22s %12.4g %9.2f %8.0f %8.0f %8.2f %8.2f %6.1f%%\n", r.threads, r.h, r.cells,
                  k.name, cps, 1e9 / cps, k.bytes, k.flops, gbs, gfl, 100 * gbs / r.bw);
      csv.add(r.threads).add(r.h).add(r.cells).add(r.nodes).add(k.name).add(k.t).add(cps).add(1e9 / cps);
      csv.add(k.bytes).add(k.flops).add(gbs).add(gfl).add(r.bw).add(r.f1).add(r.f8).add(100 * gbs / r.bw);
      csv.add(load0).add(load1).end_row();
    }
  }
  for (const Result& r : rs)
    if (r.h == rs[0].h)
      std::printf("%d thread(s): triad %.1f GB/s; FMA throughput %.2f GFLOP/s one chain per item, %.2f GFLOP/s 64 "
                  "chains per item\n",
                  r.threads, r.bw, r.f1, r.f8);
  std::printf("(bytes: compulsory traffic per cell-step, counted from the kernels; flops: counted, sqrt and division "
              "as one each)\nload average at the end %s\n",
              load1.c_str());
  return 0;
}
