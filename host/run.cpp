// The time loop of one run. Per step: cell kernels (forces, ruptures), then node kernels;
// at sampling steps in between: reductions, the blow-up guard, end criteria, a row of output.
#include "run.hpp"

#include <unistd.h>

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "kernels/engine.hpp"
#include "grain_model.hpp"
#include "model.hpp"
#include "modulus.hpp"
#include "protocol.hpp"
#include "run_output.hpp"
#include "stable_dt.hpp"
#include "state_file.hpp"

namespace gbdvib {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Energy scale below which a balance residual is round-off: the energy to strain the whole
// specimen (stiffest mineral) to 1e-3 of the smallest rupture strain.
double energy_floor(const HostModel& m) {
  double area = 0.0;
  for (const CellBlockHost* b : m.blocks())
    for (double v : b->volume) area += v;
  double E = 0.0, eps_r = 1.0;
  for (const Material& mat : m.materials) {
    E = std::max(E, mat.E);
    eps_r = std::min(eps_r, mat.eps_r);
  }
  const double eps = 1e-3 * eps_r;
  return 0.5 * E * eps * eps * area;
}

class Progress {
 public:
  Progress(const CaseSpec& cs, bool quiet) : cs_(cs), on_(cs.progress && !quiet), tty_(isatty(2)) {}
  void update(long long step, double t, double strain, double stress, long long bb, long long ba,
              double wall, bool force) {
    if (!on_ || (!force && wall - last_ < (tty_ ? 0.5 : 5.0))) return;
    last_ = wall;
    const double frac = std::max({strain / cs_.stop_strain, t / cs_.stop_time, double(step) / cs_.stop_steps});
    const double eta = frac > 0 ? wall * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "%s[%s] step %lld  t %.4g ms  strain %.4f %%  stress %.2f MPa  broken %lld bonds %lld angles  %.3g steps/s  ETA <= %.0f s%s",
                 tty_ ? "\r" : "", cs_.name.c_str(), step, t * 1e3, strain * 100, stress * 1e-6, bb, ba,
                 wall > 0 ? step / wall : 0.0, eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void done() {
    if (on_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  const CaseSpec& cs_;
  bool on_, tty_;
  double last_ = -1e9;
};

std::string blowup_message(const Engine& engine, const HostModel& model, const CaseSpec& cs,
                          long long step, double t, bool finite) {
  int node = -1;
  double speed = 0.0;
  engine.locate_blowup(node, speed);
  const char* cause = cs.dt > 0.0 ? "the hand-set time step solver.dt_s exceeds the stable step"
                      : cs.safety_factor > 1.0
                          ? "solver.safety_factor > 1 puts the time step above the stability bound"
                          : "an unstable material or mesh (check mu, and the mesh for degenerate cells)";
  char msg[768];
  std::snprintf(msg, sizeof msg,
                "numerical blow-up at step %lld (t = %.6g s): %s; node %d at (%.6g, %.6g) mm moves at %.4g m/s. "
                "Likely cause: %s",
                step, t, finite ? "the energy exceeds the work put in by more than 5 %" : "non-finite forces or energies",
                node, node >= 0 ? model.x[node] * 1e3 : 0.0, node >= 0 ? model.y[node] * 1e3 : 0.0, speed, cause);
  return msg;
}

// FNV-1a over the bits of the state: equal digests mean bitwise equal states (reproducibility
// across thread counts and builds can be checked from two summaries).
std::string state_digest(const StateSnapshot& st) {
  std::uint64_t h = 1469598103934665603ull;
  auto eat = [&](const void* p, std::size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ull;
  };
  for (const auto* v : {&st.x, &st.y, &st.vx, &st.vy}) eat(v->data(), v->size() * sizeof(double));
  eat(st.broken.data(), st.broken.size() * sizeof(std::uint32_t));
  eat(st.shear_force.data(), st.shear_force.size() * sizeof(double));
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

}  // namespace

RunResult run_case(const CaseSpec& cs, const RunOptions& opt) {
  const auto t_start = Clock::now();
  RunResult res;
  const Mesh mesh = cs.mesh_file.empty()
                        ? mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape)
                        : read_msh(cs.mesh_file, cs.mesh_file_unit);
  const GrainModel gm = build_case_model(cs, mesh);
  const HostModel& model = gm.model;
  const Constraints bc = make_platens(mesh, cs);
  res.cells = model.num_cells();
  res.nodes = model.num_nodes();
  const bool joint = cs.grain_boundary.normal_contact == NormalContact::joint;
  res.dt_bound = stable_dt(model, 1.0, joint ? cs.grain_boundary.k_n : 0.0);
  res.dt = cs.dt > 0.0 ? cs.dt : cs.safety_factor * res.dt_bound;

  EngineOptions eo;
  eo.dt = res.dt;
  eo.damping = cs.damping;
  eo.precision = cs.precision;
  eo.skip_angles = opt.skip_angles;
  eo.skip_interfaces = opt.skip_interfaces;
  eo.skip_crack_faces = opt.skip_crack_faces;
  eo.contact = cs.grain_boundary;
  auto engine = make_engine(model, bc, eo);
  res.angle_kernel = engine->runs_angle_kernel();

  const bool files = !opt.out_dir.empty();
  if (files) std::filesystem::create_directories(opt.out_dir);
  const auto out = [&](const char* name) { return files ? opt.out_dir + "/" + name : std::string(); };
  SeriesWriter series(out("timeseries.csv"));
  Progress progress(cs, opt.quiet);

  const double height = cs.height, width = bc.loaded_width;
  const double floor = energy_floor(model);
  double disp = 0.0, t = 0.0;  // top platen displacement (m, signed), time (s)
  long long step = 0, bb = 0, ba = 0;
  std::vector<double> strains, stresses;
  const auto t_loop = Clock::now();
  for (;; ++step) {
    const bool last = t >= cs.stop_time || step >= cs.stop_steps;
    engine->compute_forces();
    const double scale = ramp_scale(cs, t + 0.5 * res.dt);
    if (step % cs.sample_every != 0 && !last) {
      engine->advance(scale);
      disp += bc.top_velocity * scale * res.dt;
      t += res.dt;
      continue;
    }
    const Sample s = engine->advance_sampled(scale);
    const double strain = -bc.stress_sign * disp / height + 0.0;
    const double stress = bc.stress_sign * 0.5 * (s.top_force - s.bottom_force) / width;
    const SeriesRow row{t, strain, stress, s.broken_bonds, s.broken_angles, s.strain_energy, s.kinetic_energy,
                        s.external_work, s.damping_dissipation, s.rupture_energy, s.intra_tensile,
                        s.intra_shear, s.inter_tensile, s.inter_shear};
    disp += bc.top_velocity * scale * res.dt;
    t += res.dt;
    // The guard reads ½ m v(n+½)², which grows without bound in an instability (the balance's
    // ½ m v(n−½)·v(n+½) can stay bounded even then).
    const double excess = row.U + s.kinetic_energy_half + row.D + row.R - row.W;
    if (!s.finite || (excess > 0.05 * std::max(row.W, row.U + row.K) && excess > floor)) {
      res.blew_up = true;
      res.diagnosis = blowup_message(*engine, model, cs, step, row.time, s.finite);
      res.stop_reason = "blow-up";
      break;
    }
    engine->keep_good_state(step + 1, t);
    series.row(row);
    res.series.push_back(row);
    strains.push_back(strain);
    stresses.push_back(stress);
    bb = s.broken_bonds;
    ba = s.broken_angles;
    if (stress > res.peak_stress) {
      res.peak_stress = stress;
      res.strain_at_peak = strain;
    }
    progress.update(step, row.time, strain, stress, bb, ba, seconds_since(t_loop), false);
    if (last) {
      res.stop_reason = t >= cs.stop_time ? "time limit (stop.time_s)" : "step limit (stop.steps)";
      break;
    }
    if (strain >= cs.stop_strain) {
      res.stop_reason = "strain limit (stop.strain)";
      break;
    }
    if (bb + ba > 0 && strain > res.strain_at_peak && stress < cs.stop_post_peak_fraction * res.peak_stress) {
      res.stop_reason = "stress fell below stop.post_peak_fraction of the peak";
      break;
    }
  }
  ++step;  // the step that broke out of the loop was taken too
  res.steps = step;
  res.loop_wall_s = seconds_since(t_loop);
  progress.update(step, t, strains.empty() ? 0 : strains.back(), stresses.empty() ? 0 : stresses.back(), bb, ba,
                  res.loop_wall_s, true);
  progress.done();
  series.flush();

  const ModulusFit fit = fit_modulus(strains, stresses);
  res.youngs_modulus = fit.E;
  res.modulus_method = fit.method;
  if (!res.series.empty()) {
    const SeriesRow& r = res.series.back();
    res.balance_error = r.W > 0 ? std::abs(r.W - (r.U + r.K + r.D + r.R)) / r.W : 0.0;
  }
  const StateSnapshot final_state = res.blew_up ? engine->good_state() : engine->current_state(step, t);
  res.state_digest = state_digest(final_state);
  if (files) write_state(out(res.blew_up ? "last_good_state.h5" : "final_state.h5"), model, final_state);
  res.wall_s = seconds_since(t_start);
  if (files)
    write_summary(out("summary.json"), cs, res, bb, ba, mesh.num_tri(), mesh.num_quad(),
                  Kokkos::DefaultExecutionSpace().concurrency());
  return res;
}

}  // namespace gbdvib
