// The time loop of one run. Per step: the protocol's settings for the step (phase, platen
// rate, confining load, the SFUT's release: host/run/phases.hpp), the cell kernels (forces,
// ruptures), the node kernels; at sampling steps in between: reductions, the blow-up guard,
// events, end criteria (host/run/end_criteria.hpp), a row of output. Snapshots and checkpoints
// at their intervals, a clean end on a signal (host/run/output_schedule.hpp); the result and
// its files after the loop (host/run/run_finish.hpp).
#include "host/run/run.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>

#include "host/analysis/fragment_energy.hpp"
#include "host/analysis/fragments.hpp"
#include "host/case/digest.hpp"
#include "host/model/cell_energy.hpp"
#include "host/model/grain_model.hpp"
#include "host/model/model.hpp"
#include "host/model/stable_dt.hpp"
#include "host/run/checkpoint.hpp"
#include "host/run/end_criteria.hpp"
#include "host/run/energy_guard.hpp"
#include "host/run/output_schedule.hpp"
#include "host/run/phases.hpp"
#include "host/run/progress.hpp"
#include "host/run/protocol.hpp"
#include "host/run/run_finish.hpp"
#include "kernels/engine.hpp"

namespace gbdvib {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::confining: return "confining";
    case Phase::loading: return "loading";
    case Phase::unloading: return "unloading";
    case Phase::flight: return "flight";
  }
  return "?";
}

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

std::string blowup_message(const Engine& engine, const HostModel& model, const CaseSpec& cs,
                          long long step, double t, bool finite, const EnergyVerdict& v) {
  if (finite && v.fault != EnergyFault::created && v.fault != EnergyFault::none) {
    // energy destroyed or an account negative: a law's bookkeeping, not an instability
    char msg[768];
    std::snprintf(msg, sizeof msg,
                  "energy guard at step %lld (t = %.6g s): %s. Likely cause: a force law whose energy "
                  "and forces disagree (the run's accounts are in timeseries.csv)",
                  step, t, v.text.c_str());
    return msg;
  }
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
                step, t, finite ? v.text.c_str() : "non-finite forces or energies",
                node, node >= 0 ? model.x[node] * 1e3 : 0.0, node >= 0 ? model.y[node] * 1e3 : 0.0, speed, cause);
  return msg;
}


const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

}  // namespace

// FNV-1a over the bits of the state: equal digests mean bitwise equal states (reproducibility
// across thread counts and builds can be checked from two summaries).
std::string state_digest(const StateSnapshot& st) {
  Fnv1a h;
  for (const auto* v : {&st.x, &st.y, &st.vx, &st.vy}) h.add(v->data(), v->size() * sizeof(double));
  h.add(st.rupture_mask.data(), st.rupture_mask.size() * sizeof(std::uint32_t));
  h.add(st.shear_force.data(), st.shear_force.size() * sizeof(double));
  return h.hex();
}

RunResult run_case(const CaseSpec& cs, const RunOptions& opt) {
  const auto t_start = Clock::now();
  RunResult res;
  const Mesh mesh = cs.mesh_file.empty()
                        ? mesh_rectangle(cs.thickness, cs.height, cs.mesh_size, cs.shape, cs.mesh_algorithm)
                        : read_msh(cs.mesh_file, cs.mesh_file_unit);
  const GrainModel gm = build_case_model(cs, mesh);
  const HostModel& model = gm.model;
  const Constraints bc = make_platens(mesh, cs);
  res.cells = model.num_cells();
  res.mesh_orientation_order = orientation_order(mesh);
  res.nodes = model.num_nodes();
  const bool joint = cs.grain_boundary.normal_contact == NormalContact::joint;
  res.dt_bound = stable_dt(model, 1.0, joint ? cs.grain_boundary.k_n : 0.0);
  res.dt = cs.dt > 0.0 ? cs.dt : cs.safety_factor * res.dt_bound;

  EngineOptions eo;
  eo.dt = res.dt;
  eo.damping = cs.damping;
  if (cs.damping_reference == DampingReference::platens) {
    // v_ref,y = v_top (y − y_b) / (y_t − y_b): the velocity of a node if the specimen between the
    // platens stretched evenly (the ramp's scale is applied by the engine).
    const auto [ymin, ymax] = std::minmax_element(mesh.y.begin(), mesh.y.end());
    eo.damping_frame_rate = bc.top_velocity / (*ymax - *ymin);
    eo.damping_frame_y = *ymin;
  }
  eo.precision = cs.precision;
  eo.skip_angles = opt.skip_angles;
  eo.skip_interfaces = opt.skip_interfaces;
  eo.skip_crack_faces = opt.skip_crack_faces;
  eo.fuse_step = opt.fuse_step;
  eo.tile_cells = opt.tile_cells;
  eo.nonlocal_refresh_steps = opt.nonlocal_refresh_steps;
  eo.contact = contact_law(cs.grain_boundary);
  auto engine = make_engine(model, bc, eo);
  res.angle_kernel = engine->runs_angle_kernel();

  const bool sfut = cs.test == TestKind::sfut;
  const std::string digest = restart_digest(cs.resolved_toml);
  LoopState ls;
  Phases phases(cs, bc, model, *engine, ls, res.dt);
  ls.phase = phases.first();
  if (!opt.restart.empty()) {
    EngineCheckpoint ec;
    read_checkpoint(opt.restart, digest, ec, ls);  // refuses a checkpoint of another case
    engine->restore(ec);
    engine->set_peak(ls.peak, ls.strain_at_peak);
    res.restarted_from = opt.restart;
  }

  FragmentOptions fo;
  fo.speed_threshold = cs.sfut.ejection_speed;
  OutputSchedule out(cs, opt, model, *engine, ls, fo, digest);
  EndCriteria ends(cs);
  Progress progress(cs, opt.quiet);
  const double floor = energy_floor(model);
  bool negative_angles = false;  // λ < 0 somewhere: R may go negative legitimately (host/run/energy_guard.hpp)
  for (const CellBlockHost* b : model.blocks())
    for (double l : b->lambda) negative_angles |= l < 0.0;

  const long long first_step = ls.step;
  const auto t_loop = Clock::now();
  for (;;) {
    const long long step = ls.step;
    const bool last = ends.last_step(ls);
    const double scale = phases.begin_step();
    if (!last && step % cs.sample_every != 0 && !phases.release_possible()) {
      // A step with nothing for the host between its halves: one pass (the same bits). The
      // peak reads the slots, which the node update leaves as the cell pass wrote them.
      engine->step(scale);
      phases.track_peak();
      phases.step_taken(scale);
    } else {
      engine->compute_forces();
      phases.track_peak();
      std::optional<EngineCheckpoint> final_step;  // the state to put back after the last sample
      if (last) final_step = engine->checkpoint(ls.step, ls.t);
      const bool release_now = phases.release_now(last);
      if (!release_now && !last && step % cs.sample_every != 0) {
        engine->advance(scale);
        phases.step_taken(scale);
      } else {
        const Sample s = engine->advance_sampled(scale);
        SeriesRow row = phases.row_of(s);
        if (final_step)
          engine->restore(*final_step);
        else
          phases.step_taken(scale);
        // The guard reads ½ m v(n+½)², which grows without bound in an instability (the
        // balance's ½ m v(n−½)·v(n+½) can stay bounded even then).
        const EnergyVerdict verdict = check_energy({row.W, row.U, row.K, s.kinetic_energy_half, row.D, row.R}, floor, negative_angles);
        if (!s.finite || verdict.fault != EnergyFault::none) {
          res.blew_up = true;
          res.diagnosis = blowup_message(*engine, model, cs, step, row.time, s.finite, verdict);
          res.stop_reason = !s.finite || verdict.fault == EnergyFault::created ? "blow-up" : "energy guard";
          break;
        }
        engine->keep_good_state(ls.step, ls.t);
        phases.after_sample(row, release_now, step);
        if (sfut && ls.release.done) {
          // Fragments of the state at the end of this step, and each cell's largest strain energy.
          const StateSnapshot now = engine->current_state(ls.step, ls.t);
          const FragmentStats fr = analyse_fragments(model, now, fo);
          raise_to(ls.peak_cell_strain,
                   cell_strain_energy(model, now, cs.grain_boundary, engine->crack_faces_active()));
          row.ejected_fragments = fr.ejected;
          row.ejected_mass = fr.ejected_mass;
          row.ejected_kinetic_energy = fr.ejected_kinetic_energy;
          row.flying_kinetic_energy = fr.flying_kinetic_energy;
        }
        out.row(row);
        ls.bb = s.broken_bonds;
        ls.ba = s.broken_angles;
        engine->peak(ls.peak, ls.strain_at_peak);  // over every step so far, this one included
        if (release_now) out.event("release");
        const bool past_peak = ls.bb + ls.ba > 0 && row.strain > ls.strain_at_peak;
        out.after_sample(row, past_peak);
        progress.update(ls.phase, ls.step, ls.t, row.strain, row.stress, row.broken_cells,
                        ends.progress(ls, row, phases.release_target()), ls.step - first_step,
                        seconds_since(t_loop), false);
        if (last) {
          res.stop_reason = ends.reason();
          break;
        }
        const EndCriteria::Failure failure = ends.after_sample(ls, row, past_peak);
        if (failure != EndCriteria::Failure::none) out.decide_post_peak();
        if (failure == EndCriteria::Failure::flight) out.event("failure");
      }
    }
    // Between steps: snapshots and checkpoints at their intervals, a signal.
    out.between_steps();
    // A run whose end is decided takes its last sample first: one step, not worth a restart.
    if (!ends.decided()) {
      if (const int sig = out.interrupted()) {
        res.interrupted_by = sig;
        res.stop_reason = std::string("interrupted by ") + signal_name(sig);
        out.checkpoint();
        break;
      }
    }
  }
  if (!res.blew_up && !res.interrupted_by) out.decide_post_peak();  // the run ended: what is known decides
  res.steps = ls.step;
  res.time = ls.t;
  res.loop_wall_s = seconds_since(t_loop);
  engine->nonlocal_screen_record(res.nonlocal_averages, res.nonlocal_cell_passes);
  const SeriesRow& now = out.latest();
  progress.update(ls.phase, ls.step, ls.t, now.strain, now.stress, now.broken_cells,
                  ends.progress(ls, now, phases.release_target()), ls.step - first_step, res.loop_wall_s, true);
  progress.done();
  out.flush();
  finish_run(cs, mesh, model, *engine, ls, out, fo, t_start, res);
  return res;
}

}  // namespace gbdvib
