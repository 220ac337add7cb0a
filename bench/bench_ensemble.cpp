// Mesh convergence over microstructures. One granite specimen's strength depends on where its
// grains fall as much as on the mesh (on the 40 × 20 mm UCS, five seeds at 1 mm span 84–148
// MPa), so one run per setting cannot say whether a mesh is converged: this bench runs the
// same case over several grain seeds at each mesh and platen velocity and compares ensemble
// means, each with its standard error, against the finest mesh at the slowest loading.
//
// Writes, in --out: accuracy_ensemble.csv (per test, quantity, mesh, velocity: n, mean, sample
// std, standard error, min, max, error of the mean against the reference mean and that error's
// standard error, mean wall time and cell-steps, the per-seed values) and
// accuracy_ensemble_meta.json. The runs go to accuracy_runs.tsv, shared with bench_accuracy
// (a run both need is run once). --shard K/N runs every N-th run from the K-th, so two
// processes on two cores share a sweep; the tables are written by whichever finishes with all
// the runs in the file, or by a later call with --tables-only over the runs there are (a
// partial grid: each group says its n; the reference is the finest mesh at the slowest
// velocity with two runs or more).
//
//   bench_ensemble [--tests ucs,tension] [--meshes 2,1,0.5,0.25] [--velocities 0.2,0.05]
//                  [--seeds 1,2,3,4] [--shard K/N] [--tables-only] [--out bench/results]
#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "host/case/case_file.hpp"
#include "host/run/run.hpp"
#include "run_store.hpp"

using namespace gbdvib;
namespace bu = gbdvib::bench;

namespace {

struct Args {
  std::vector<std::string> tests = {"ucs", "tension"};
  std::vector<double> meshes = {2, 1, 0.5, 0.25}, velocities = {0.2, 0.05};
  std::vector<unsigned> seeds = {1, 2, 3, 4};
  int shard = 0, shards = 1;
  bool tables_only = false;
  std::string out = std::string(GBDVIB_SOURCE_DIR) + "/bench/results";
};

struct Quantity {
  std::string name, unit;
  double bu::Measured::*field;
};

struct Test {
  std::string name, file;
  std::vector<Quantity> quantities;
};

// One run of the sweep: its place in the grid and its --set overrides.
struct Point {
  const Test* test;
  double mesh, velocity;
  unsigned seed;
  std::vector<std::string> sets;
  std::string key;
};

struct Stats {
  int n = 0;
  double mean = NAN, std = NAN, sem = NAN, min = NAN, max = NAN;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = int(v.size());
  if (v.empty()) return s;
  double sum = 0;
  s.min = s.max = v[0];
  for (double x : v) {
    sum += x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
    s.sem = s.std / std::sqrt(double(s.n));
  }
  return s;
}

template <class T>
std::vector<T> parse_list(const std::string& s) {
  std::vector<T> v;
  for (const std::string& f : bu::split(s)) v.push_back(T(std::atof(f.c_str())));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return bu::option_value("bench_ensemble", argc, argv, i); };
    if (a == "--tests") args.tests = bu::split(next());
    else if (a == "--meshes") args.meshes = parse_list<double>(next());
    else if (a == "--velocities") args.velocities = parse_list<double>(next());
    else if (a == "--seeds") args.seeds = parse_list<unsigned>(next());
    else if (a == "--tables-only") args.tables_only = true;
    else if (a == "--out") args.out = next();
    else if (a == "--shard") {
      const std::string v = next();
      if (std::sscanf(v.c_str(), "%d/%d", &args.shard, &args.shards) != 2 || args.shards < 1 || args.shard < 0 ||
          args.shard >= args.shards) {
        std::fprintf(stderr, "bench_ensemble: --shard %s: expected K/N with 0 <= K < N\n", v.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr,
                   "usage: bench_ensemble [--tests ucs,tension] [--meshes 2,1,0.5,0.25] [--velocities 0.2,0.05]\n"
                   "                      [--seeds 1,2,3,4] [--shard K/N] [--tables-only] [--out DIR]\n");
      return 2;
    }
  }
  for (const std::string& t : args.tests)
    if (t != "ucs" && t != "tension") {
      std::fprintf(stderr, "bench_ensemble: --tests: '%s' is not one of ucs, tension\n", t.c_str());
      return 2;
    }
  Kokkos::ScopeGuard guard(argc, argv);
  const int threads = Kokkos::DefaultExecutionSpace().concurrency();
  const std::string src = GBDVIB_SOURCE_DIR;
  // The specimen and output overrides of bench_accuracy, so that its runs are reused here.
  const std::vector<std::string> base = {"geometry.height_mm=40", "geometry.thickness_mm=20", "output.progress=false",
                                         "output.pictures=false", "output.snapshot_events=false"};
  std::vector<Test> tests;
  for (const std::string& t : args.tests)
    if (t == "ucs")
      tests.push_back({"ucs", "paper/ucs.toml",
                       {{"UCS", "MPa", &bu::Measured::peak_MPa}, {"E", "GPa", &bu::Measured::E_GPa}}});
    else
      tests.push_back({"tension", "paper/tension.toml", {{"sigma_t", "MPa", &bu::Measured::peak_MPa}}});

  // The grid, validated before any run (a bad value is refused by the case reader here).
  std::vector<Point> points;
  for (const Test& t : tests)
    for (double m : args.meshes)
      for (double v : args.velocities)
        for (unsigned s : args.seeds) {
          Point p{&t, m, v, s, base, ""};
          p.sets.push_back("mesh.size_mm=" + bu::num(m));
          p.sets.push_back("loading.platen_velocity_m_s=" + bu::num(v));
          p.sets.push_back("grains.seed=" + std::to_string(s));
          p.key = text_digest(load_case(src + "/cases/" + t.file, p.sets).resolved_toml);
          points.push_back(std::move(p));
        }

  const std::string runs_path = args.out + "/accuracy_runs.tsv";
  const std::string load_start = bu::load_average();
  std::printf("bench_ensemble: %zu runs (%zu tests x %zu meshes x %zu velocities x %zu seeds), shard %d/%d, %d thread%s, "
              "load average at start %s (1, 5, 15 min)\n",
              points.size(), tests.size(), args.meshes.size(), args.velocities.size(), args.seeds.size(), args.shard,
              args.shards, threads, threads > 1 ? "s" : "", load_start.c_str());
  if (!args.tables_only) {
    int done = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (int(i % args.shards) != args.shard) continue;
      const Point& p = points[i];
      bu::RunStore store(runs_path);  // reread: another shard may have added runs
      if (store.find(p.key)) continue;
      const CaseSpec cs = load_case(src + "/cases/" + p.test->file, p.sets);
      const bu::Measured m = bu::measure_run(cs, bu::load1);
      std::string joined;
      for (std::size_t k = base.size(); k < p.sets.size(); ++k) joined += (joined.empty() ? "" : " ") + p.sets[k];
      store.add(p.key, p.test->name, joined, m);
      ++done;
      std::printf("  ran %-8s mesh %5g mm  v %6g m/s  seed %2u: %7lld cells %8lld steps %9.2f s  load %.2f  peak %.4g "
                  "MPa  E %.4g GPa\n",
                  p.test->name.c_str(), p.mesh, p.velocity, p.seed, m.cells, m.steps, m.wall_s, m.load, m.peak_MPa,
                  m.E_GPa);
      std::fflush(stdout);
    }
    std::printf("shard %d/%d: %d runs made\n", args.shard, args.shards, done);
  }

  const bu::RunStore store(runs_path);
  int missing = 0;
  for (const Point& p : points) missing += store.find(p.key) ? 0 : 1;
  if (missing && !args.tables_only) {
    std::printf("%d of %zu runs are not in %s yet (another shard?): the tables are written when all are in "
                "(or by --tables-only, over the runs there are)\n",
                missing, points.size(), runs_path.c_str());
    return 0;
  }
  const std::string load_end = bu::load_average();
  bu::Csv csv(args.out + "/accuracy_ensemble.csv",
              {"test", "quantity", "unit", "mesh_mm", "velocity_m_s", "is_default", "is_reference", "n", "mean", "std",
               "sem", "min", "max", "error_pct", "error_sem_pct", "wall_mean_s", "cell_steps_mean", "load_max",
               "values"});
  for (const Test& t : tests) {
    const CaseSpec cs0 = load_case(src + "/cases/" + t.file, base);
    // The reference: the finest mesh, at the slowest velocity with at least two runs there
    // (--tables-only may see a partial grid: a group without runs is left out of the table).
    const double ref_mesh = *std::min_element(args.meshes.begin(), args.meshes.end());
    double ref_v = NAN;
    for (double v : args.velocities) {
      int runs = 0;
      for (const Point& p : points) runs += p.test == &t && p.mesh == ref_mesh && p.velocity == v && store.find(p.key);
      if (runs >= 2 && !(v >= ref_v)) ref_v = v;
    }
    if (!std::isfinite(ref_v)) {
      std::printf("%s: fewer than two runs at the finest mesh (%g mm) at any velocity: no table\n", t.name.c_str(),
                  ref_mesh);
      continue;
    }
    for (const Quantity& q : t.quantities) {
      auto values = [&](double m, double v, double* wall, double* cs, double* load) {
        std::vector<double> out;
        double w = 0, c = 0, l = 0;
        for (const Point& p : points) {
          if (p.test != &t || p.mesh != m || p.velocity != v || !store.find(p.key)) continue;
          const bu::Measured& r = *store.find(p.key);
          // A run that blew up or whose modulus fit found no loading branch has no value.
          const double x = r.blew_up ? NAN : r.*q.field;
          if (std::isfinite(x) && x > 0) out.push_back(x);
          w += r.wall_s;
          c += double(r.cells) * double(r.steps);
          l = std::max(l, r.load);
        }
        int runs = 0;
        for (const Point& p : points) runs += p.test == &t && p.mesh == m && p.velocity == v && store.find(p.key);
        const double n = std::max(1, runs);
        if (wall) *wall = w / n;
        if (cs) *cs = c / n;
        if (load) *load = l;
        return out;
      };
      const Stats ref = stats(values(ref_mesh, ref_v, nullptr, nullptr, nullptr));
      std::printf("%s %s (%s): reference (mesh %g mm, v %g m/s) mean %.4g ± %.2g (standard error) over %d seeds\n",
                  t.name.c_str(), q.name.c_str(), q.unit.c_str(), ref_mesh, ref_v, ref.mean, ref.sem, ref.n);
      std::printf("  %8s %9s %3s %10s %9s %9s %10s %10s %10s\n", "mesh mm", "v m/s", "n", "mean", "std", "sem",
                  "error %", "± %", "wall s");
      for (double m : args.meshes)
        for (double v : args.velocities) {
          double wall, cs, load;
          const std::vector<double> vals = values(m, v, &wall, &cs, &load);
          if (vals.empty()) continue;
          const Stats s = stats(vals);
          const bool is_ref = m == ref_mesh && v == ref_v;
          const double err = 100.0 * (s.mean - ref.mean) / ref.mean;
          // The standard error of the difference of two independent means, relative to the
          // reference mean (the reference's own spread is part of the uncertainty).
          const double err_sem = is_ref ? 0.0 : 100.0 * std::sqrt(s.sem * s.sem + ref.sem * ref.sem) / ref.mean;
          const bool is_def = std::fabs(m - cs0.mesh_size * 1e3) < 1e-9 && std::fabs(v - cs0.platen_velocity) < 1e-12;
          std::printf("  %8g %9g %3d %10.4g %9.3g %9.3g %10.2f %10.2f %10.2f%s\n", m, v, s.n, s.mean, s.std, s.sem,
                      err, err_sem, wall, is_def ? "  (case defaults)" : (is_ref ? "  (reference)" : ""));
          std::string joined;
          for (double x : vals) joined += (joined.empty() ? "" : ";") + bu::num(x);
          csv.add(t.name).add(q.name).add(q.unit).add(m).add(v).add(is_def ? 1 : 0).add(is_ref ? 1 : 0).add(s.n);
          csv.add(s.mean).add(s.std).add(s.sem).add(s.min).add(s.max).add(err).add(err_sem).add(wall).add(cs);
          csv.add(load).add(joined).end_row();
        }
    }
  }
  std::ofstream meta(args.out + "/accuracy_ensemble_meta.json");
  std::string overrides, seeds;
  for (const auto& s : base) overrides += (overrides.empty() ? "" : " ") + s;
  for (unsigned s : args.seeds) seeds += (seeds.empty() ? "" : ",") + std::to_string(s);
  meta << "{\n  \"command\": \"" << bu::command_line(argc, argv) << "\",\n  \"date\": \"" << bu::now_string()
       << "\",\n  \"threads\": \"" << threads << "\",\n  \"cpu\": \"" << bu::cpu_model()
       << "\",\n  \"load_average_start\": \"" << load_start << "\",\n  \"load_average_end\": \"" << load_end
       << "\",\n  \"overrides\": \"" << overrides << "\",\n  \"seeds\": \"" << seeds << "\"\n}\n";
  std::printf("load average at the end %s; table in %s/accuracy_ensemble.csv\n", load_end.c_str(), args.out.c_str());
  return 0;
}
