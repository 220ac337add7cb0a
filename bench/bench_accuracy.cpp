// Run time against error: E and UCS (uniaxial compression), σ_t (direct tension), and the
// SFUT's peak stress and ejected kinetic energy, each against a reference run (finest mesh,
// slowest loading), over one knob at a time from the case file's defaults: mesh size, platen
// velocity, time-step safety factor, float vs double, local damping; then the same knobs at the
// case's default mesh against the slowest loading at that mesh, and a few combinations. Small
// granite specimens (a 2-core machine cannot sweep 100 × 50 mm at 0.25 mm): 40 × 20 mm for
// UCS and tension, 60 × 30 mm for the SFUT with a given reference UCS.
//
// Writes, in --out: accuracy_<quantity>.csv per quantity (knob, value, wall time, quantity,
// error, ...), accuracy_<test>_meta.json, and accuracy_runs.tsv, one line per run keyed by a
// digest of the resolved case: a later invocation reuses the runs it finds there (so an
// interrupted sweep resumes); delete it after changing the code.
//
//   bench_accuracy [--tests ucs,tension,sfut]
//                  [--knobs mesh,velocity,safety,precision,damping,at_default_mesh,combo]
//                  [--ref-mesh 0.25] [--ref-velocity 0.025] [--sfut-ref-mesh 0.5]
//                  [--sfut-ref-velocity 0.05] [--sfut-reference-ucs-mpa 60] [--out bench/results]
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "run_store.hpp"
#include "host/case/case_file.hpp"
#include "host/run/run.hpp"

using namespace gbdvib;
namespace bu = gbdvib::bench;
using bu::Measured;
using bu::RunStore;
using bu::split;
using bu::has;
using bu::num;
using bu::figure;

namespace {

struct Args {
  std::vector<std::string> tests = {"ucs", "tension", "sfut"};
  std::vector<std::string> knobs = {"mesh", "velocity", "safety", "precision", "damping", "at_default_mesh", "combo"};
  double ref_mesh = 0.25, ref_velocity = 0.025;
  double sfut_ref_mesh = 0.5, sfut_ref_velocity = 0.05;
  double sfut_ucs_mpa = 60;  // MPa: release at 48 MPa, below the strength of every mesh here
  std::string out = std::string(GBDVIB_SOURCE_DIR) + "/bench/results";
};

// One configuration: the knob it varies, its value as printed, the --set overrides, whether
// the value is the case file's, and the variant whose result its error is taken against.
struct Variant {
  std::string knob, value;
  std::vector<std::string> sets;
  bool is_default = false;
  int against = 0;
};

struct Quantity {
  std::string name, unit;
  double Measured::*field;
};

struct Study {
  std::string test, file;
  std::vector<std::string> base;  // specimen and output overrides
  std::vector<Quantity> quantities;
  double ref_mesh, ref_velocity;
};

// The case file's own settings, which the knobs vary one at a time.
struct Defaults {
  double mesh_mm, velocity, safety, damping;
  bool is_float;
};

// The variants: the reference first; the mesh sizes at the case's defaults; the other knobs
// one at a time at the reference mesh (error against the reference); the same at the case's
// default mesh against the slowest loading there (half the reference velocity); combinations
// of quick settings.
std::vector<Variant> variants(const Study& st, const Defaults& d, const std::vector<std::string>& knobs) {
  std::vector<Variant> out;
  const std::string ms = "mesh.size_mm=", vs = "loading.platen_velocity_m_s=";
  auto add = [&](const std::string& knob, const std::string& value, std::vector<std::string> sets, bool def,
                 int against) { out.push_back({knob, value, sets, def, against}); };
  add("reference", "mesh " + num(st.ref_mesh) + " mm, v " + num(st.ref_velocity) + " m/s",
      {ms + num(st.ref_mesh), vs + num(st.ref_velocity)}, false, 0);
  if (has(knobs, "mesh")) {
    std::vector<double> meshes = {2.0, 1.0, 0.5, 0.25, d.mesh_mm};
    std::sort(meshes.rbegin(), meshes.rend());
    meshes.erase(std::unique(meshes.begin(), meshes.end()), meshes.end());
    for (double m : meshes)
      if (m >= st.ref_mesh) add("mesh_mm", num(m), {ms + num(m)}, m == d.mesh_mm, 0);
  }
  for (int pass = 0; pass < 2; ++pass) {
    const bool at_ref = pass == 0;
    if (!at_ref && (!has(knobs, "at_default_mesh") || d.mesh_mm == st.ref_mesh)) continue;
    const double mesh = at_ref ? st.ref_mesh : d.mesh_mm;
    const double slowest = at_ref ? st.ref_velocity : 0.5 * st.ref_velocity;
    const std::string m = ms + num(mesh), suffix = at_ref ? "" : "@" + num(mesh) + "mm";
    int against = 0;
    if (!at_ref) {
      against = int(out.size());
      add("reference" + suffix, "v " + num(slowest) + " m/s", {m, vs + num(slowest)}, false, against);
    }
    if (has(knobs, "velocity")) {
      std::vector<double> vs_list = {0.4, 0.2, 0.1, 0.05, 0.025, 0.0125, d.velocity};
      std::sort(vs_list.rbegin(), vs_list.rend());
      vs_list.erase(std::unique(vs_list.begin(), vs_list.end()), vs_list.end());
      for (double v : vs_list)
        if (v > slowest) add("velocity_m_s" + suffix, num(v), {m, vs + num(v)}, v == d.velocity, against);
    }
    if (has(knobs, "safety"))
      for (double s : {0.5, d.safety, 0.95})
        add("safety_factor" + suffix, num(s), {m, "solver.safety_factor=" + num(s)}, s == d.safety, against);
    if (has(knobs, "precision"))
      for (const char* p : {"double", "float"})
        add("precision" + suffix, p, {m, std::string("solver.precision=") + p},
            (std::string(p) == "float") == d.is_float, against);
    if (has(knobs, "damping"))
      for (double a : {0.5, d.damping, 0.9})
        add("damping" + suffix, num(a), {m, "loading.damping=" + num(a)}, a == d.damping, against);
  }
  if (has(knobs, "combo"))
    for (double m : {1.0, 0.5}) {
      if (m <= st.ref_mesh) continue;
      for (double v : {0.1, 0.05}) add("combo", "mesh " + num(m) + " + v " + num(v), {ms + num(m), vs + num(v)}, false, 0);
      add("combo", "mesh " + num(m) + " + float", {ms + num(m), "solver.precision=float"}, false, 0);
    }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return bu::option_value("bench_accuracy", argc, argv, i); };
    if (a == "--tests") args.tests = split(next());
    else if (a == "--knobs") args.knobs = split(next());
    else if (a == "--ref-mesh") args.ref_mesh = std::atof(next().c_str());
    else if (a == "--ref-velocity") args.ref_velocity = std::atof(next().c_str());
    else if (a == "--sfut-ref-mesh") args.sfut_ref_mesh = std::atof(next().c_str());
    else if (a == "--sfut-ref-velocity") args.sfut_ref_velocity = std::atof(next().c_str());
    else if (a == "--sfut-reference-ucs-mpa") args.sfut_ucs_mpa = std::atof(next().c_str());
    else if (a == "--out") args.out = next();
    else {
      std::fprintf(stderr, "bench_accuracy: unknown option %s (see the header of bench/bench_accuracy.cpp)\n", a.c_str());
      return 2;
    }
  }
  Kokkos::ScopeGuard guard(argc, argv);
  const int threads = Kokkos::DefaultExecutionSpace().concurrency();
  const std::string src = GBDVIB_SOURCE_DIR;
  const std::vector<std::string> quiet = {"output.progress=false", "output.pictures=false",
                                          "output.snapshot_events=false"};
  const std::vector<std::string> small = {"geometry.height_mm=40", "geometry.thickness_mm=20"};
  std::vector<Study> studies;
  if (has(args.tests, "ucs"))
    studies.push_back({"ucs", "paper/ucs.toml", small,
                       {{"UCS", "MPa", &Measured::peak_MPa}, {"E", "GPa", &Measured::E_GPa}}, args.ref_mesh,
                       args.ref_velocity});
  if (has(args.tests, "tension"))
    studies.push_back({"tension", "paper/tension.toml", small, {{"sigma_t", "MPa", &Measured::peak_MPa}},
                       args.ref_mesh, args.ref_velocity});
  if (has(args.tests, "sfut"))
    studies.push_back({"sfut", "paper/sfut.toml",
                       {"geometry.height_mm=60", "geometry.thickness_mm=30",
                        "sfut.reference_ucs_MPa=" + num(args.sfut_ucs_mpa)},
                       {{"sfut_peak", "MPa", &Measured::peak_MPa}, {"sfut_ejected_ke", "J/m", &Measured::ejected_ke}},
                       args.sfut_ref_mesh, args.sfut_ref_velocity});
  RunStore store(args.out + "/accuracy_runs.tsv");

  for (const Study& st : studies) {
    const std::string load_start = bu::load_average();
    std::printf("bench_accuracy %s: %d thread%s, load average at start %s (1, 5, 15 min)\n", st.test.c_str(), threads,
                threads > 1 ? "s" : "", load_start.c_str());
    std::vector<std::string> base = st.base;
    base.insert(base.end(), quiet.begin(), quiet.end());
    const CaseSpec cs0 = load_case(src + "/cases/" + st.file, base);
    const Defaults d{cs0.mesh_size * 1e3, cs0.platen_velocity, cs0.safety_factor, cs0.damping,
                     cs0.precision == Precision::f32};
    std::printf("case defaults: mesh %g mm, platen velocity %g m/s, safety factor %g, %s, damping %g\n", d.mesh_mm,
                d.velocity, d.safety, d.is_float ? "float" : "double", d.damping);
    int fresh_runs = 0;
    auto measure = [&](const Variant& v) -> const Measured& {
      std::vector<std::string> sets = base;
      sets.insert(sets.end(), v.sets.begin(), v.sets.end());
      const CaseSpec cs = load_case(src + "/cases/" + st.file, sets);
      const std::string key = text_digest(cs.resolved_toml);
      if (const Measured* m = store.find(key)) return *m;
      const Measured m = bu::measure_run(cs, bu::load1);
      ++fresh_runs;
      std::string joined;
      for (const auto& s : v.sets) joined += (joined.empty() ? "" : " ") + s;
      std::printf("  ran %-20s %-24s %7lld cells %8lld steps %9.2f s  load %.2f  %s\n", v.knob.c_str(),
                  v.value.c_str(), m.cells, m.steps, m.wall_s, m.load, m.stop_reason.c_str());
      std::fflush(stdout);
      return store.add(key, st.test, joined, m);
    };
    const std::vector<Variant> vars = variants(st, d, args.knobs);
    std::vector<Measured> results;
    for (const Variant& v : vars) results.push_back(measure(v));

    const std::string load_end = bu::load_average();
    for (const Quantity& q : st.quantities) {
      const double qref = results[0].*q.field;
      bu::Csv csv(args.out + "/accuracy_" + q.name + ".csv",
                  {"knob", "value", "default", "wall_time_s", "quantity", "unit", "error_pct", "against", "cells",
                   "steps", "cell_steps", "load_1min", "stop_reason"});
      std::printf("%s (%s): reference %.5g %s\n", q.name.c_str(), q.unit.c_str(), qref, q.unit.c_str());
      std::printf("  %-20s %-24s %10s %12s %10s %9s\n", "knob", "value", "wall (s)", q.unit.c_str(), "error (%)",
                  "load");
      for (std::size_t k = 0; k < vars.size(); ++k) {
        const Measured& m = results[k];
        const double val = m.blew_up ? NAN : m.*q.field;
        const int ag = vars[k].against;
        const double qa = ag == 0 ? qref : results[ag].*q.field;
        const double err = 100.0 * (val - qa) / qa;
        std::printf("  %-20s %-24s %10.2f %12.5g %10s %9.2f\n", vars[k].knob.c_str(),
                    (vars[k].value + (vars[k].is_default ? " *" : "")).c_str(), m.wall_s, val,
                    std::isfinite(err) ? num(err).c_str() : "n/a", m.load);
        csv.add(vars[k].knob).add(vars[k].value).add(vars[k].is_default ? 1 : 0).add(m.wall_s).add(val).add(q.unit);
        csv.add(err).add(ag == 0 ? std::string("reference") : vars[ag].knob + " " + vars[ag].value);
        csv.add(m.cells).add(m.steps).add(double(m.cells) * double(m.steps)).add(m.load).add(m.stop_reason).end_row();
      }
    }
    std::ofstream meta(args.out + "/accuracy_" + st.test + "_meta.json");
    std::string overrides;
    for (const auto& s : base) overrides += (overrides.empty() ? "" : " ") + s;
    meta << "{\n  \"command\": \"" << bu::command_line(argc, argv) << "\",\n  \"date\": \"" << bu::now_string()
         << "\",\n  \"threads\": \"" << threads << "\",\n  \"cpu\": \"" << bu::cpu_model()
         << "\",\n  \"load_average_start\": \"" << load_start << "\",\n  \"load_average_end\": \"" << load_end
         << "\",\n  \"test\": \"" << st.test << "\",\n  \"case\": \"cases/" << st.file << "\",\n  \"overrides\": \""
         << overrides << "\",\n  \"reference_mesh_mm\": " << st.ref_mesh
         << ",\n  \"reference_velocity_m_s\": " << st.ref_velocity << ",\n  \"default_mesh_mm\": " << d.mesh_mm
         << ",\n  \"default_velocity_m_s\": " << d.velocity << ",\n  \"default_safety_factor\": " << d.safety
         << ",\n  \"default_damping\": " << d.damping << ",\n  \"default_precision\": \""
         << (d.is_float ? "float" : "double") << "\",\n  \"reference_cells\": " << results[0].cells
         << ",\n  \"reference_wall_s\": " << results[0].wall_s << ",\n  \"runs_this_invocation\": " << fresh_runs
         << "\n}\n";
    std::printf("load average at the end %s; tables in %s/accuracy_*.csv\n", load_end.c_str(), args.out.c_str());
  }
  return 0;
}
