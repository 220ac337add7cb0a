// The time loop of one run. Per step: the protocol's settings for the step (phase, platen
// rate, confining load, the SFUT's release), the cell kernels (forces, ruptures), the node
// kernels; at sampling steps in between: reductions, the blow-up guard, events, end criteria,
// a row of output. Snapshots and checkpoints at their intervals, a clean end on a signal.
#include "host/run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "host/run/checkpoint.hpp"
#include "host/case/digest.hpp"
#include "host/run/energy_guard.hpp"
#include "host/pictures/failure_picture.hpp"
#include "host/model/cell_energy.hpp"
#include "host/analysis/fragment_energy.hpp"
#include "host/analysis/fragments.hpp"
#include "host/model/grain_model.hpp"
#include "host/run/interrupt.hpp"
#include "kernels/engine.hpp"
#include "host/model/model.hpp"
#include "host/analysis/modulus.hpp"
#include "host/run/progress.hpp"
#include "host/run/protocol.hpp"
#include "host/run/run_figures.hpp"
#include "host/run/run_output.hpp"
#include "host/io/snapshots.hpp"
#include "host/model/stable_dt.hpp"
#include "host/io/state_file.hpp"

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
  h.add(st.broken.data(), st.broken.size() * sizeof(std::uint32_t));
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
  const double dt = res.dt;

  EngineOptions eo;
  eo.dt = dt;
  eo.damping = cs.damping;
  eo.precision = cs.precision;
  eo.skip_angles = opt.skip_angles;
  eo.skip_interfaces = opt.skip_interfaces;
  eo.skip_crack_faces = opt.skip_crack_faces;
  eo.contact = contact_law(cs.grain_boundary);
  auto engine = make_engine(model, bc, eo);
  res.angle_kernel = engine->runs_angle_kernel();

  const bool sfut = cs.test == TestKind::sfut;
  const bool confined = cs.test == TestKind::confined_compression && cs.confining_pressure > 0.0;
  const std::string digest = restart_digest(cs.resolved_toml);
  LoopState ls;
  ls.phase = confined ? Phase::confining : Phase::loading;
  if (!opt.restart.empty()) {
    EngineCheckpoint ec;
    read_checkpoint(opt.restart, digest, ec, ls);  // refuses a checkpoint of another case
    engine->restore(ec);
    engine->set_peak(ls.peak, ls.strain_at_peak);
    res.restarted_from = opt.restart;
  }

  const bool files = !opt.out_dir.empty();
  // From here on files are written: a signal is recorded and ends the loop with a checkpoint.
  if (opt.handle_signals) record_interrupts();
  if (files) std::filesystem::create_directories(opt.out_dir);
  const auto out = [&](const std::string& name) { return files ? opt.out_dir + "/" + name : std::string(); };
  // A restart rewrites the rows up to the checkpoint: the file is then the same bytes as an
  // uninterrupted run's.
  SeriesWriter series(out("timeseries.csv"));
  for (const SeriesRow& r : ls.series) series.row(r);
  const bool want_snapshots = files && (cs.snapshot_every_steps > 0 || cs.snapshot_every_strain > 0 ||
                                        cs.snapshot_every_time > 0 || cs.snapshot_events || sfut);
  std::unique_ptr<SnapshotWriter> snaps;
  if (want_snapshots)
    snaps = std::make_unique<SnapshotWriter>(out("snapshots.h5"), out("snapshots.xdmf"), model,
                                             opt.restart.empty() ? -1 : ls.step);
  if (snaps) snaps->set_case_name(cs.name);
  Progress progress(cs, opt.quiet);

  const double height = cs.height, width = bc.loaded_width;
  const double floor = energy_floor(model);
  bool negative_angles = false;  // λ < 0 somewhere: R may go negative legitimately (host/run/energy_guard.hpp)
  for (const CellBlockHost* b : model.blocks())
    for (double l : b->lambda) negative_angles |= l < 0.0;
  const double release_target = cs.sfut.release_fraction * cs.sfut.reference_ucs;  // Pa
  const double confining_end = cs.confining_ramp_time + cs.confining_hold_time;
  const double frame_dt = cs.sfut.after_failure_time > 0 ? cs.sfut.after_failure_time / 50 : 2e-5;
  FragmentOptions fo;
  fo.speed_threshold = cs.sfut.ejection_speed;
  SeriesRow now{};  // the latest row
  if (!ls.series.empty()) now = ls.series.back();

  const auto write_event = [&](const char* name, const StateSnapshot& st, const SnapshotMeta& meta) {
    if (snaps && (cs.snapshot_events || std::string(name) == "interval")) snaps->write(st, meta);
    if (cs.pictures && std::string(name) != "interval") {
      FailurePictureOptions po;
      po.case_name = cs.name;
      // the burst's ejected pieces, by the run's own threshold; other tests have no free face
      po.fragments = fo;
      po.mark_ejected = cs.test == TestKind::sfut;
      draw_failure_png(out(failure_picture_name(name, st.step)), model, st, meta, po);
    }
  };
  const auto event = [&](const char* name) {
    if (!files) return;
    write_event(name, engine->current_state(ls.step, ls.t), SnapshotMeta{name, now.strain, now.stress});
  };
  // The post_peak event is decided after the peak: the candidate is the first sample 3 % below
  // the running peak once 0.5 % of the cells hold a rupture (a few grazing interface bonds fail at
  // a small stress, and the early loading wave would pass for a peak without it); a later rise
  // above that peak drops it (it was a dip on the way up); it is written when the stress falls
  // to stop.post_peak_fraction of the peak, or when the run ends. Not in the checkpoint: a run
  // restarted between the two takes its first sample below 97 % of the peak as the candidate.
  bool pp_candidate = false;
  double pp_peak = 0.0;
  std::optional<StateSnapshot> pp_state;
  SnapshotMeta pp_meta;
  const auto decide_post_peak = [&]() {
    if (!pp_candidate || ls.post_peak_event) return;
    ls.post_peak_event = true;
    if (files && pp_state) write_event("post_peak", *pp_state, pp_meta);
    pp_state.reset();
  };
  const auto checkpoint = [&]() {
    if (!files) return;
    series.flush();
    engine->peak(ls.peak, ls.strain_at_peak);
    write_checkpoint(out("checkpoint.h5"), digest, engine->checkpoint(ls.step, ls.t), ls);
  };
  // The run's progress towards the end criterion nearest by this measure, and its name: the ETA
  // says what it is the time to. The post-peak stop, which most runs end at, cannot be foreseen
  // before the peak, so the ETA before it is an upper bound (to stop.strain, usually).
  const auto fraction_done = [&]() {
    Progress::Fraction f{now.strain / cs.stop_strain, "stop.strain"};
    const auto take = [&](double x, const char* to) {
      if (x > f.value) f = {x, to};
    };
    take(ls.t / cs.stop_time, "stop.time_s");
    take(double(ls.step) / cs.stop_steps, "stop.steps");
    if (sfut && !ls.released && release_target > 0)
      take(0.5 * now.stress / release_target, "the end (the SFUT's release taken as half way)");
    if (ls.failed && cs.sfut.after_failure_time > 0)
      take(0.5 + 0.5 * (ls.t - ls.failure_time) / cs.sfut.after_failure_time, "sfut.after_failure_time_s's end");
    return f;
  };

  const long long first_step = ls.step;
  const auto t_loop = Clock::now();
  // An end criterion seen in a sample of step n (the engine already at n + 1) ends the run at
  // n + 1; stop.steps and stop.time_s end it before the step that would pass them. Either way
  // the last iteration samples the final step without keeping its advance (the engine is put
  // back), so that the last row, summary.json and final_state.h5 describe the same step.
  std::string pending_stop;
  for (;;) {
    const long long step = ls.step;
    if (pending_stop.empty() && (ls.t >= cs.stop_time || step >= cs.stop_steps))
      pending_stop = ls.t >= cs.stop_time ? "time limit (stop.time_s)" : "step limit (stop.steps)";
    const bool last = !pending_stop.empty();
    // The protocol's settings for the step from t to t + dt, at its midpoint.
    const double tm = ls.t + 0.5 * dt;
    if (confined) engine->set_load_scale(std::min(1.0, tm / cs.confining_ramp_time));
    if (ls.phase == Phase::confining && ls.t >= confining_end) {
      ls.phase = Phase::loading;
      ls.t_load0 = ls.t;
    }
    const double scale = ls.phase == Phase::confining ? 0.0 : ramp_scale(cs, tm - ls.t_load0);
    engine->compute_forces();
    engine->track_peak(bc.stress_sign * 0.5 / width, -bc.stress_sign * ls.disp / height);
    bool sampled = step % cs.sample_every == 0 || last;
    bool release_now = false;
    std::optional<EngineCheckpoint> final_step;  // the state to put back after the last sample
    if (last) final_step = engine->checkpoint(ls.step, ls.t);
    if (sfut && !ls.released && ls.near_release && !last) {
      double top, bottom;
      engine->platen_forces(top, bottom);
      if (bc.stress_sign * 0.5 * (top - bottom) / width >= release_target) release_now = sampled = true;
    }
    if (release_now) {
      // The right face is free from this step's update on; the dynamic phase's damping too.
      engine->set_held_masks(released_masks(bc));
      engine->set_damping(cs.sfut.damping_after_release);
    }
    if (!sampled) {
      engine->advance(scale);
      ls.disp += bc.top_velocity * scale * dt;
      ls.t += dt;
      ++ls.step;
    } else {
      const Sample s = engine->advance_sampled(scale);
      SeriesRow row{ls.t, -bc.stress_sign * ls.disp / height + 0.0,
                    bc.stress_sign * 0.5 * (s.top_force - s.bottom_force) / width, s.broken_bonds,
                    s.broken_angles, s.strain_energy, s.kinetic_energy, s.external_work,
                    s.damping_dissipation, s.rupture_energy, s.intra_tensile, s.intra_shear,
                    s.inter_tensile, s.inter_shear};
      row.phase = ls.phase;
      row.broken_cells = s.broken_cells;
      if (final_step) {
        engine->restore(*final_step);
      } else {
        ls.disp += bc.top_velocity * scale * dt;
        ls.t += dt;
        ++ls.step;
      }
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
      if (release_now) {
        ls.released = true;
        ls.phase = row.phase = Phase::unloading;
        ls.release_step = step;
        ls.release_time = row.time;
        ls.release_stress = row.stress;
        ls.release_strain = row.strain;
        ls.release_U = row.U;
        ls.next_frame_time = ls.t;
        // The baseline of the account of what flies: where the energy is at the release.
        const EngineCheckpoint at = engine->checkpoint(ls.step, ls.t);
        ls.release_cell_strain = cell_strain_energy(model, at.state, cs.grain_boundary, at.crack_faces);
        ls.release_cell_rupture = at.released;
        ls.release_cell_friction = at.friction;
      }
      if (sfut && !ls.released && row.stress >= 0.9 * release_target) ls.near_release = true;
      if (sfut && ls.released) {
        // Fragments of the state at the end of this step.
        const FragmentStats fr = analyse_fragments(model, engine->current_state(ls.step, ls.t), fo);
        row.ejected_fragments = fr.ejected;
        row.ejected_mass = fr.ejected_mass;
        row.ejected_kinetic_energy = fr.ejected_kinetic_energy;
        row.flying_kinetic_energy = fr.flying_kinetic_energy;
      }
      series.row(row);
      ls.series.push_back(row);
      now = row;
      ls.bb = s.broken_bonds;
      ls.ba = s.broken_angles;
      engine->peak(ls.peak, ls.strain_at_peak);  // over every step so far, this one included
      if (release_now) event("release");
      const bool past_peak = ls.bb + ls.ba > 0 && row.strain > ls.strain_at_peak;
      if (!ls.post_peak_event) {
        if (pp_candidate && ls.peak > pp_peak) {  // risen past that peak: it was not the peak
          pp_candidate = false;
          pp_state.reset();
        }
        if (!pp_candidate && past_peak && row.stress < 0.97 * ls.peak &&
            double(row.broken_cells) >= 0.005 * double(res.cells)) {
          pp_candidate = true;
          pp_peak = ls.peak;
          pp_meta = SnapshotMeta{"post_peak", row.strain, row.stress};
          if (files) pp_state = engine->current_state(ls.step, ls.t);
        }
      }
      if (cs.snapshot_every_strain > 0 && row.strain >= ls.next_snapshot_strain) {
        event("interval");
        ls.next_snapshot_strain = (std::floor(row.strain / cs.snapshot_every_strain) + 1) * cs.snapshot_every_strain;
      }
      progress.update(ls.phase, ls.step, ls.t, row.strain, row.stress, row.broken_cells, fraction_done(),
                      ls.step - first_step, seconds_since(t_loop), false);
      if (last) {
        res.stop_reason = pending_stop;
        break;
      }
      if (row.strain >= cs.stop_strain) pending_stop = "strain limit (stop.strain)";
      if (!ls.failed && past_peak && row.stress < cs.stop_post_peak_fraction * ls.peak) {
        decide_post_peak();
        ls.failed = true;
        ls.failure_time = ls.t;
        if (!sfut || !ls.released || cs.sfut.after_failure_time <= 0) {
          if (pending_stop.empty())
            pending_stop = sfut && !ls.released
                               ? "the specimen failed before the release (stop.post_peak_fraction of the peak)"
                               : "stress fell below stop.post_peak_fraction of the peak";
        } else {
          ls.phase = Phase::flight;
          event("failure");
        }
      }
      if (pending_stop.empty() && ls.phase == Phase::flight && ls.t >= ls.failure_time + cs.sfut.after_failure_time)
        pending_stop = "failure, then sfut.after_failure_time of flight";
    }
    // Between steps: snapshots and checkpoints at their intervals, a signal.
    if ((cs.snapshot_every_steps > 0 && ls.step % cs.snapshot_every_steps == 0) ||
        (cs.snapshot_every_time > 0 && ls.t >= ls.next_snapshot_time)) {
      event("interval");
      if (cs.snapshot_every_time > 0)
        while (ls.next_snapshot_time <= ls.t) ls.next_snapshot_time += cs.snapshot_every_time;
    } else if (sfut && ls.released && ls.t >= ls.next_frame_time && cs.snapshot_every_steps == 0) {
      event("interval");  // the unloading phase's frames, for the animation
      ls.next_frame_time += frame_dt;
    }
    if (cs.checkpoint_every_steps > 0 && ls.step % cs.checkpoint_every_steps == 0) checkpoint();
    // A run whose end is decided takes its last sample first: one step, not worth a restart.
    if (pending_stop.empty() && ((opt.handle_signals && interrupt_signal() != 0) ||
                                 (opt.interrupt_at_step > 0 && ls.step == opt.interrupt_at_step))) {
      res.interrupted_by = opt.handle_signals && interrupt_signal() != 0 ? interrupt_signal() : SIGINT;
      res.stop_reason = std::string("interrupted by ") + signal_name(res.interrupted_by);
      checkpoint();
      break;
    }
  }
  if (!res.blew_up && !res.interrupted_by) decide_post_peak();  // the run ended: what is known decides
  res.steps = ls.step;
  res.time = ls.t;
  res.loop_wall_s = seconds_since(t_loop);
  progress.update(ls.phase, ls.step, ls.t, now.strain, now.stress, now.broken_cells, fraction_done(),
                  ls.step - first_step, res.loop_wall_s, true);
  progress.done();
  series.flush();

  res.series = ls.series;
  engine->peak(ls.peak, ls.strain_at_peak);
  res.peak_stress = ls.peak;
  res.strain_at_peak = ls.strain_at_peak;
  res.released = ls.released;
  res.release_step = ls.release_step;
  res.release_time = ls.release_time;
  res.release_stress = ls.release_stress;
  res.release_strain = ls.release_strain;
  res.release_strain_energy = ls.release_U;
  {
    // The modulus of the loading phase before any release (the SFUT's is laterally held).
    std::vector<double> strains, stresses;
    for (const SeriesRow& r : ls.series)
      if (r.phase == Phase::loading) {
        strains.push_back(r.strain);
        stresses.push_back(r.stress);
      }
    const ModulusFit fit = fit_modulus(strains, stresses);
    res.youngs_modulus = fit.E;
    res.modulus_method = fit.method + (sfut ? "; loading phase with both lateral faces held in x (a constrained modulus)"
                                            : confined ? "; loading phase under the confining pressure" : "");
  }
  if (!ls.series.empty()) {
    const SeriesRow& r = ls.series.back();
    res.balance_error = r.W > 0 ? std::abs(r.W - (r.U + r.K + r.D + r.R)) / r.W : 0.0;
  }
  const StateSnapshot final_state = res.blew_up ? engine->good_state() : engine->current_state(ls.step, ls.t);
  res.state_digest = state_digest(final_state);
  fo.speed_threshold = cs.sfut.ejection_speed;
  // The components of the final state, found once for the fragment statistics and the account.
  const Components pieces = find_components(model, final_state);
  const FragmentStats burst = analyse_fragments(model, final_state, pieces, fo);
  if (sfut && ls.released && !res.blew_up && !ls.release_cell_strain.empty()) {
    const EngineCheckpoint end = engine->checkpoint(ls.step, ls.t);
    const CellAccounts at{ls.release_cell_strain, ls.release_cell_rupture, ls.release_cell_friction};
    const CellAccounts now{cell_strain_energy(model, final_state, cs.grain_boundary, end.crack_faces), end.released,
                           end.friction};
    res.flying = flying_energy(model, final_state, pieces, fo, at, now);
  }
  if (files) {
    if (res.flying) write_flying_energy_csv(out("fragments.csv"), *res.flying);
    write_state(out(res.blew_up ? "last_good_state.h5" : "final_state.h5"), model, final_state);
    if (!res.blew_up && !res.interrupted_by) event("end");
  }
  res.wall_s = seconds_since(t_start);
  res.figures = run_figures(cs, res, burst);
  if (files)
    write_summary(out("summary.json"), cs, res, burst, mesh.num_tri(), mesh.num_quad(),
                  kernel_concurrency());
  return res;
}

}  // namespace gbdvib
