// Numerical stability under stress, one table (case, measured, expected, verdict), also written
// as stability.csv:
//  (a) the largest stable time-step safety factor, found by bisection on solver.safety_factor
//      (stable: no blow-up over --steps steps of UCS loading), for each mineral of
//      cases/granite.toml alone (biotite's μ 0.3 > 0.25 gives λ < 0) and for the granite with
//      its grain boundaries, with and without local damping, against the Gershgorin bound
//      (host/model/stable_dt.hpp; ω_Gershgorin/ω_max from power iteration is the undamped limit);
//      the default 0.9 must sit below every measured limit;
//  (b) long undamped free vibration (10^6 steps, a pre-strain, no loading): energy drift in
//      double and float;
//  (c) bad meshes read from .msh files: slivers (angles < 10°), a strongly graded mesh (their
//      stable limits), and an inverted element (must be rejected naming the file and element);
//  (d) large motion: a free body rotated and moved far (static), then spinning and flying
//      (dynamic): no spurious strain energy beyond the physical centrifugal stretch.
//
//   bench_stability [--parts a,b,c,d] [--steps 4000] [--long-steps 1000000] [--out bench/results]
#include <Kokkos_Core.hpp>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "bench_util.hpp"
#include "host/case/case_file.hpp"
#include "host/model/grain_model.hpp"
#include "host/mesh/mesh.hpp"
#include "host/model/model.hpp"
#include "host/run/run.hpp"
#include "host/model/stable_dt.hpp"
#include "kernels/engine.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
namespace bu = gbdvib::bench;

namespace {

struct Row {
  std::string part, name, measured, unit, expected, verdict, note;
};
std::vector<Row> rows;
void add(const std::string& part, const std::string& name, const std::string& measured, const std::string& unit,
         const std::string& expected, bool ok, const std::string& note = "") {
  rows.push_back({part, name, measured, unit, expected, ok ? "ok" : "FAIL", note});
  std::printf("  %-52s %-14s %-10s %-40s %s\n", name.c_str(), measured.c_str(), unit.c_str(), expected.c_str(),
              ok ? "ok" : "FAIL");
  std::fflush(stdout);
}
std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

const std::string src = GBDVIB_SOURCE_DIR;

// ---- (a) and (c): the largest stable safety factor -------------------------------------

bool stable_at(CaseSpec cs, double s, long long steps) {
  cs.safety_factor = s;
  cs.stop_steps = steps;
  RunOptions o;
  o.quiet = true;
  const RunResult r = run_case(cs, o);
  return !r.blew_up;
}

// Bisection on [lo, hi] to `tol`: the largest safety factor with no blow-up. Returns hi when
// hi is stable (the case-file limit is < 2).
double stable_limit(const CaseSpec& cs, long long steps, double lo = 0.5, double hi = 1.99, double tol = 2e-3) {
  if (stable_at(cs, hi, steps)) return hi;
  if (!stable_at(cs, lo, steps)) return 0.0;
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (stable_at(cs, mid, steps) ? lo : hi) = mid;
  }
  return lo;
}

// ω_Gershgorin / ω_max (power iteration) of the case's model: the undamped free-body limit.
double bound_ratio(const CaseSpec& cs) {
  const Mesh mesh = cs.mesh_file.empty() ? mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape)
                                         : read_msh(cs.mesh_file, cs.mesh_file_unit);
  const GrainModel gm = build_case_model(cs, mesh);
  return omega_max_gershgorin(gm.model) / omega_max_power(gm.model, 4000);
}

void limit_row(const std::string& part, const std::string& name, CaseSpec cs, long long steps) {
  cs.progress = false;
  cs.pictures = false;
  cs.snapshot_events = false;
  const double ratio = bound_ratio(cs);
  for (double alpha : {cs.damping, 0.0}) {
    CaseSpec c = cs;
    c.damping = alpha;
    const double lim = stable_limit(c, steps);
    const bool ok = lim > 0.9;
    add(part, name + ", damping " + fmt("%.2g", alpha), fmt("%.3f", lim), "s_max",
        alpha == 0.0 ? "> 0.9; undamped theory " + fmt("%.3f", ratio) : "> 0.9 (the default)", ok,
        "omega_Gershgorin/omega_max = " + fmt("%.4f", ratio));
  }
}

CaseSpec small_ucs(const std::string& file, double mesh_mm) {
  return load_case(src + "/cases/" + file, {"geometry.height_mm=20", "geometry.thickness_mm=10",
                                            "mesh.size_mm=" + fmt("%g", mesh_mm), "output.progress=false"});
}

void part_a(long long steps) {
  std::printf("(a) largest stable safety factor, bisection over %lld steps of UCS loading (20 x 10 mm at 0.5 mm)\n",
              steps);
  const CaseSpec granite = small_ucs("ucs_granite.toml", 0.5);
  for (const Material& m : granite.minerals) {
    CaseSpec cs = granite;
    cs.minerals.clear();
    cs.mineral_fractions.clear();
    cs.material = m;
    limit_row("a", m.name + " alone (mu " + fmt("%.2g", m.mu) + (m.mu > 0.25 ? ", lambda < 0)" : ")"), cs, steps);
  }
  limit_row("a", "granite with grain boundaries", granite, steps);
}

// ---- (b): long undamped runs -----------------------------------------------------------

struct Drift {
  double fluctuation;  // max |E(t) − E(0)| / E(0) over the run
  double drift;        // |mean E over the second half − mean E over the first half| / E(0)
  double gain;         // (E(end) − E(0)) / E(0)
  double strain_rms;   // √(2 E(0) / (E·area)): the pre-strain's rms equivalent strain
};

// Free vibration from a smooth non-uniform pre-strain of about `amp` (as tests/model/test_dynamics.cpp),
// damping 0, no constraints; the energy U + K sampled every `every` steps.
Drift long_run(const Material& mat, Precision p, long long steps, long long every, double amp = 1e-4) {
  const double W = 0.010, H = 0.005;
  const Mesh mesh = mesh_rectangle(W, H, 0.001, CellShape::triangle);
  const HostModel m = build_model(mesh, {mat}, std::vector<std::uint8_t>(mesh.num_cells(), 0));
  EngineOptions o;
  o.dt = stable_dt(m, 0.9);
  o.damping = 0.0;
  o.precision = p;
  auto e = make_engine(m, BoundaryArrays{}, o);
  StateSnapshot s;
  s.x = m.x;
  s.y = m.y;
  for (std::size_t n = 0; n < s.x.size(); ++n) {
    s.x[n] = m.x[n] + amp * m.x[n] * (1 + m.y[n] / H);
    s.y[n] = m.y[n] + 0.5 * amp * std::sin(m.x[n] / W * M_PI) * 1e-3;
  }
  s.vx.assign(s.x.size(), 0.0);
  s.vy.assign(s.x.size(), 0.0);
  s.rupture_mask.assign(m.num_cells(), 0);
  e->set_state(s);
  std::vector<double> energy;
  for (long long k = 0; k <= steps; ++k) {
    e->compute_forces();
    if (k % every == 0) {
      const Sample smp = e->advance_sampled(1.0);
      energy.push_back(smp.strain_energy + smp.kinetic_energy);
    } else {
      e->advance(1.0);
    }
  }
  const double e0 = energy.front();
  double fl = 0, m1 = 0, m2 = 0;
  const std::size_t half = energy.size() / 2;
  for (std::size_t i = 0; i < energy.size(); ++i) {
    fl = std::max(fl, std::abs(energy[i] - e0) / e0);
    if (i < half) m1 += energy[i] / half;
    else m2 += energy[i] / (energy.size() - half);
  }
  return {fl, std::abs(m2 - m1) / e0, (energy.back() - e0) / e0, std::sqrt(2 * e0 / (mat.E * W * H))};
}

void part_b(long long steps) {
  std::printf("(b) undamped free vibration, %lld steps, 10 x 5 mm at 1 mm, pre-strain about 1e-4\n", steps);
  Material feldspar;  // the defaults are the paper's feldspar
  Material biotite;
  biotite.name = "biotite";
  biotite.E = 7.11e9;
  biotite.mu = 0.3;
  biotite.eps_r = 4.1e-3;
  biotite.eps_theta = 3.28e-3;
  const double u = std::ldexp(1.0, -24);  // float's unit round-off
  for (const auto& [name, mat] : {std::pair<std::string, Material>{"feldspar", feldspar}, {"biotite (lambda < 0)", biotite}}) {
    for (Precision p : {Precision::f64, Precision::f32}) {
      const auto t0 = bu::Clock::now();
      const Drift d = long_run(mat, p, steps, 1000);
      const std::string c = name + (p == Precision::f64 ? ", double" : ", float");
      const std::string note = "drift " + fmt("%.3g", d.drift) + ", gain " + fmt("%.3g", d.gain) + ", fluctuation " +
                               fmt("%.3g", d.fluctuation) + " of E(0); " + fmt("%.0f", bu::since(t0)) + " s";
      if (p == Precision::f64) {
        // Leapfrog is symplectic: its energy error is bounded, of the order (ω dt)² times the
        // energy that has spread into the fastest modes, and does not grow with time.
        add("b", c + ": energy error, max over the run", fmt("%.3g", d.fluctuation), "of E(0)",
            "< 1e-3 (bounded: O((w dt)^2) of the fast modes' energy)", d.fluctuation < 1e-3, note);
        add("b", c + ": drift, mean 2nd half - mean 1st half", fmt("%.3g", d.drift), "of E(0)",
            "< 1e-3 (within the bounded error: no secular drift)", d.drift < 1e-3, note);
      } else {
        // Float: the kernel forms the stretch and the bond rotations in double and rounds only
        // them (kernels/cell_forces.hpp), so their round-off is relative to the deformation.
        // Rounding the bond vectors to float first would re-randomize an error of u·l0 every
        // step: kicks that random-walk into internal energy, (u √N / ε_rms)² of E(0) (`walk`;
        // measured 0.165 feldspar, 0.301 biotite before). Now bounded like double.
        const double walk = std::pow(u * std::sqrt(double(steps)) / d.strain_rms, 2);
        add("b", c + ": energy gained by the end", fmt("%.3g", d.gain), "of E(0)",
            "|gain| < 1e-3 (bounded as in double; a rounding walk would give " + fmt("%.2g", walk) + ")",
            std::abs(d.gain) < 1e-3, note);
        add("b", c + ": drift, mean 2nd half - mean 1st half", fmt("%.3g", d.drift), "of E(0)",
            "< 1e-3 (within the bounded error: no secular drift)", d.drift < 1e-3, note);
      }
    }
  }
}

// ---- (c): bad meshes -------------------------------------------------------------------

// A gmsh 2.2 ASCII file of triangles on a structured grid with node columns at xs and rows
// at ys (mm), each grid cell cut along its diagonal; `flip` reverses the element with that
// tag (1-based; 0: none).
void write_grid_msh(const std::string& path, const std::vector<double>& xs, const std::vector<double>& ys,
                    int flip = 0) {
  std::ofstream f(path);
  const int nx = int(xs.size()), ny = int(ys.size());
  f << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << nx * ny << "\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) f << j * nx + i + 1 << " " << xs[i] << " " << ys[j] << " 0\n";
  f << "$EndNodes\n$Elements\n" << 2 * (nx - 1) * (ny - 1) << "\n";
  int tag = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i + 1, b = a + 1, c = a + nx + 1, d = a + nx;
      for (const auto& t : {std::array<int, 3>{a, b, c}, std::array<int, 3>{a, c, d}}) {
        ++tag;
        const bool rev = tag == flip;
        f << tag << " 2 2 0 1 " << t[0] << " " << (rev ? t[2] : t[1]) << " " << (rev ? t[1] : t[2]) << "\n";
      }
    }
  f << "$EndElements\n";
}


void part_c(long long steps, const std::string& dir) {
  std::printf("(c) bad meshes (feldspar UCS on 10 x 20 mm meshes read from .msh files)\n");
  std::vector<double> xs, ys;
  auto range = [](double a, double b, int n) {
    std::vector<double> v;
    for (int i = 0; i <= n; ++i) v.push_back(a + (b - a) * i / n);
    return v;
  };
  auto mesh_case = [&](const std::string& file) {
    CaseSpec cs = load_case(src + "/cases/ucs_homogeneous.toml",
                            {"geometry.height_mm=20", "geometry.thickness_mm=10", "output.progress=false"});
    cs.mesh_file = file;
    cs.mesh_file_unit = 1e-3;
    return cs;
  };
  {  // slivers: 1 mm wide, 0.125 mm tall grid cells: angles of atan(1/8) = 7.1°
    const std::string file = dir + "/slivers.msh";
    write_grid_msh(file, range(0, 10, 10), range(0, 20, 160));
    const Mesh m = read_msh(file, 1e-3);
    limit_row("c", "slivers (min angle " + fmt("%.1f", min_angle_deg(m)) + " deg)", mesh_case(file), steps);
  }
  {  // strongly graded: cell sizes growing geometrically by 1.25 per column from 0.1 mm to ~2 mm
    std::vector<double> gx = {0};
    for (double h = 0.1; gx.back() < 10;) {
      gx.push_back(std::min(10.0, gx.back() + h));
      h *= 1.25;
    }
    if (10 - gx[gx.size() - 2] < 0.5 * (gx[gx.size() - 2] - gx[gx.size() - 3])) gx.erase(gx.end() - 2);
    const std::string file = dir + "/graded.msh";
    write_grid_msh(file, gx, range(0, 20, 40));
    const Mesh m = read_msh(file, 1e-3);
    double hmin = 1e9, hmax = 0;
    for (std::size_t i = 1; i < gx.size(); ++i) {
      hmin = std::min(hmin, gx[i] - gx[i - 1]);
      hmax = std::max(hmax, gx[i] - gx[i - 1]);
    }
    limit_row("c", "graded (" + fmt("%.2g", hmin) + " to " + fmt("%.2g", hmax) + " mm, min angle " +
                       fmt("%.1f", min_angle_deg(m)) + " deg)",
              mesh_case(file), steps);
  }
  {  // one inverted element among 800
    const std::string file = dir + "/inverted.msh";
    write_grid_msh(file, range(0, 10, 10), range(0, 20, 40), 137);
    std::string msg;
    try {
      read_msh(file, 1e-3);
    } catch (const std::exception& e) {
      msg = e.what();
    }
    const bool names = msg.find(file) != std::string::npos && msg.find("element 137") != std::string::npos;
    add("c", "inverted element 137 of 800", msg.empty() ? "accepted" : "rejected", "",
        "rejected, naming the file and element 137", !msg.empty() && names, msg);
    if (!msg.empty()) std::printf("    message: %s\n", msg.c_str());
  }
}

// ---- (d): large motion -------------------------------------------------------------------

// Equivalent strain of a strain energy U over the body: sqrt(2U / (E·area)).
double eq_strain(double U, double E, double area) { return std::sqrt(std::max(0.0, 2 * U / (E * area))); }

void part_d() {
  std::printf("(d) large motion of a free 5 x 5 mm feldspar body at 0.5 mm\n");
  const Mesh mesh = mesh_rectangle(0.005, 0.005, 0.0005, CellShape::triangle);
  Material mat;
  const HostModel m = build_model(mesh, {mat}, std::vector<std::uint8_t>(mesh.num_cells(), 0));
  const double area = 0.005 * 0.005, cx = 0.0025, cy = 0.0025;
  for (Precision p : {Precision::f64, Precision::f32}) {
    const char* pn = p == Precision::f64 ? "double" : "float";
    {  // static: rotated by θ and moved 1 m (200 body lengths): strain energy 0 up to round-off
      EngineOptions o;
      o.dt = stable_dt(m, 0.9);
      o.precision = p;
      auto e = make_engine(m, BoundaryArrays{}, o);
      double worst = 0;
      for (double th : {0.3, 1.0, 2.0, 3.0, M_PI, 4.0, 5.0, 6.0}) {
        StateSnapshot s;
        s.x.resize(m.num_nodes());
        s.y.resize(m.num_nodes());
        for (std::size_t n = 0; n < m.num_nodes(); ++n) {
          const double dx = m.x[n] - cx, dy = m.y[n] - cy;
          s.x[n] = 1.0 + cx + std::cos(th) * dx - std::sin(th) * dy;
          s.y[n] = 0.5 + cy + std::sin(th) * dx + std::cos(th) * dy;
        }
        s.vx.assign(m.num_nodes(), 0.0);
        s.vy.assign(m.num_nodes(), 0.0);
        s.rupture_mask.assign(m.num_cells(), 0);
        e->set_state(s);
        e->compute_forces();
        worst = std::max(worst, eq_strain(e->advance_sampled(1.0).strain_energy, mat.E, area));
      }
      // float: l0 and e0 are stored in float, a fixed mismatch of about u = 6e-8 in strain
      const double lim = p == Precision::f64 ? 1e-9 : 1e-6;
      add("d", std::string("rotated 0.3-6 rad, moved 1.1 m, ") + pn + ": strain", fmt("%.3g", worst), "equiv. strain",
          p == Precision::f64 ? "< 1e-9 (double round-off)" : "< 1e-6 (float l0, e0: ~u)", worst < lim);
    }
    // dynamic, undamped: spinning at ω and flying at V, each alone and both together
    for (const auto& [omega, V] : {std::pair<double, double>{300.0, 50.0}, {0.0, 50.0}, {300.0, 0.0}}) {
      EngineOptions o;
      o.dt = stable_dt(m, 0.9);
      o.precision = p;
      auto e = make_engine(m, BoundaryArrays{}, o);
      StateSnapshot s;
      s.x = m.x;
      s.y = m.y;
      s.vx.resize(m.num_nodes());
      s.vy.resize(m.num_nodes());
      for (std::size_t n = 0; n < m.num_nodes(); ++n) {
        s.vx[n] = V - omega * (m.y[n] - cy);
        s.vy[n] = 0.5 * V + omega * (m.x[n] - cx);
      }
      s.rupture_mask.assign(m.num_cells(), 0);
      e->set_state(s);
      const long long steps = 200000;
      double worst = 0, k0 = 0, kdev = 0;
      long long broken = 0;
      for (long long k = 0; k <= steps; ++k) {
        e->compute_forces();
        if (k % 500 == 0) {
          const Sample smp = e->advance_sampled(1.0);
          worst = std::max(worst, eq_strain(smp.strain_energy, mat.E, area));
          const double E = smp.kinetic_energy + smp.strain_energy;
          if (k == 0) k0 = E;
          kdev = std::max(kdev, std::abs(E - k0) / k0);
          broken = std::max(broken, smp.broken_bonds + smp.broken_angles);
        } else {
          e->advance(1.0);
        }
      }
      const double R = std::hypot(cx, cy), t = steps * o.dt;
      // Double: the physical stretch of a spinning body (≤ ρω²R²/E, R its largest radius, with
      // the overshoot of starting unstretched), none in pure flight. Float: the same plus the
      // fixed mismatch of the float l0, e0 (about u = 2^-24 in strain). The stretch and the
      // rotations are formed in double (kernels/cell_forces.hpp); were the moving bond vectors
      // rounded to float first, kicks of relative size u, re-randomized every step, would
      // random-walk into internal energy, an equivalent strain of about u·√N after N steps
      // (`walk`; measured 3.25e-5 flying, 3.69e-5 spinning before).
      const double centrifugal = mat.rho * omega * omega * R * R / mat.E;
      const double walk = std::ldexp(1.0, -24) * std::sqrt(double(steps));
      std::string what;
      if (omega > 0) what += "spinning " + fmt("%.2g", omega * t / (2 * M_PI)) + " turns";
      if (omega > 0 && V > 0) what += " and ";
      if (V > 0) what += "flying " + fmt("%.2g", std::hypot(V, 0.5 * V) * t) + " m";
      what += ", " + std::string(pn);
      const std::string note = "ruptures " + std::to_string(broken) + "; energy deviation " + fmt("%.2g", kdev) +
                               " of E(0), " + std::to_string(steps) + " steps";
      if (p == Precision::f64) {
        const double bound = omega > 0 ? centrifugal : 1e-9;
        add("d", what + ": strain", fmt("%.3g", worst), "equiv. strain",
            omega > 0 ? "<= rho w^2 R^2/E = " + fmt("%.2g", centrifugal) + " (centrifugal)"
                      : std::string("< 1e-9 (round-off)"),
            worst <= bound && broken == 0, note);
        add("d", what + ": energy deviation", fmt("%.3g", kdev), "of E(0)", "< 1e-6 (undamped, no ruptures)",
            kdev < 1e-6 && broken == 0);
      } else {
        const double bound = (omega > 0 ? centrifugal : 0.0) + 1e-6;
        add("d", what + ": strain", fmt("%.3g", worst), "equiv. strain",
            (omega > 0 ? "<= rho w^2 R^2/E + 1e-6 = " + fmt("%.2g", bound) : std::string("< 1e-6")) +
                " (float l0: ~u; a rounding walk would give " + fmt("%.2g", walk) + ")",
            worst <= bound && broken == 0, note + "; about " + fmt("%.2g", 100 * worst / mat.eps_r) + " % of eps_r");
        add("d", what + ": energy deviation", fmt("%.3g", kdev), "of E(0)", "< 1e-6 (undamped, no ruptures)",
            kdev < 1e-6 && broken == 0);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string parts = "a,b,c,d", out = src + "/bench/results";
  long long steps = 4000, long_steps = 1000000;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--parts" && i + 1 < argc) parts = argv[++i];
    else if (a == "--steps" && i + 1 < argc) steps = std::atoll(argv[++i]);
    else if (a == "--long-steps" && i + 1 < argc) long_steps = std::atoll(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_stability [--parts a,b,c,d] [--steps N] [--long-steps N] [--out DIR]\n");
      return 2;
    }
  }
  Kokkos::ScopeGuard guard(argc, argv);
  const auto t0 = bu::Clock::now();
  const std::string load0 = bu::load_average();
  std::printf("bench_stability: %d thread(s), load average %s (1, 5, 15 min)\n",
              Kokkos::DefaultExecutionSpace().concurrency(), load0.c_str());
  std::printf("  %-52s %-14s %-10s %-40s %s\n", "case", "measured", "unit", "expected", "verdict");
  // Part c's .msh files: a fresh folder under the system's temporary directory, removed at exit
  // (also when a part throws).
  const std::string dir = gbdvib::testing::program_temp_dir("gbdvib_stability_").string();
  try {
    if (parts.find('a') != std::string::npos) part_a(steps);
    if (parts.find('b') != std::string::npos) part_b(long_steps);
    if (parts.find('c') != std::string::npos) part_c(steps, dir);
    if (parts.find('d') != std::string::npos) part_d();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_stability: %s\n", e.what());
    return 1;
  }
  {
    bu::Csv csv(out + "/stability.csv", {"part", "case", "measured", "unit", "expected", "verdict", "note"});
    for (const Row& r : rows) {
      std::string note = r.note;
      if (note.find(dir) != std::string::npos) note.replace(note.find(dir), dir.size(), "<tmp>");
      csv.add(r.part).add(r.name).add(r.measured).add(r.unit).add(r.expected).add(r.verdict).add(note).end_row();
    }
  }
  bu::write_meta(out + "/stability_meta.json", bu::command_line(argc, argv),
                 std::to_string(Kokkos::DefaultExecutionSpace().concurrency()), load0, bu::load_average());
  int fails = 0;
  for (const Row& r : rows) fails += r.verdict != "ok";
  std::printf("%zu checks, %d failed; %.0f s; load average at the end %s; table in %s/stability.csv\n", rows.size(),
              fails, bu::since(t0), bu::load_average().c_str(), out.c_str());
  return fails ? 1 : 0;
}
