#include "host/run/run_finish.hpp"

#include <cmath>

#include "host/analysis/failure_band.hpp"
#include "host/analysis/fragment_energy.hpp"
#include "host/analysis/modulus.hpp"
#include "host/io/state_file.hpp"
#include "host/model/cell_energy.hpp"
#include "host/run/run_figures.hpp"
#include "host/run/run_output.hpp"

namespace gbdvib {

void finish_run(const CaseSpec& cs, const Mesh& mesh, const HostModel& model, const Engine& engine,
                LoopState& ls, OutputSchedule& out, const FragmentOptions& fo,
                std::chrono::steady_clock::time_point t_start, RunResult& res) {
  const bool sfut = cs.test == TestKind::sfut;
  res.series = ls.series;
  engine.peak(ls.peak, ls.strain_at_peak);
  res.peak_stress = ls.peak;
  res.strain_at_peak = ls.strain_at_peak;
  res.release = ls.release;
  res.approach = ls.approach;
  // An approach that never ended: every rupture of the run was at its speed.
  if (cs.approach_velocity > 0 && !res.approach.done && !ls.series.empty())
    res.approach.broken_bonds = ls.series.back().broken_bonds + ls.series.back().broken_angles;
  {
    // The modulus of the loading phase before any release (the SFUT's is laterally held).
    const bool confined = cs.test == TestKind::confined_compression && cs.confining_pressure > 0.0;
    // After a hydrostatic stage the platen starts from σ1 = σ3: the fit is of the deviator σ1 − σ3
    // (its 10-50 % of the deviator's peak), as the lab's triaxial modulus.
    const bool deviator = confined && cs.confining_stage == ConfiningStage::hydrostatic;
    std::vector<double> strains, stresses;
    for (const SeriesRow& r : ls.series)
      if (r.phase == Phase::loading) {
        strains.push_back(r.strain);
        stresses.push_back(r.stress - (deviator ? cs.confining_pressure : 0.0));
      }
    const ModulusFit fit = fit_modulus(strains, stresses);
    res.youngs_modulus = fit.E;
    res.modulus_method = fit.method + (sfut ? "; loading phase with both lateral faces held in x (a constrained modulus)"
                                            : deviator ? "; loading phase after a hydrostatic stage, of σ1 − σ3"
                                            : confined ? "; loading phase under the confining pressure" : "");
  }
  if (!ls.series.empty()) {
    const SeriesRow& r = ls.series.back();
    res.balance_error = r.W > 0 ? std::abs(r.W - (r.U + r.K + r.D + r.R)) / r.W : 0.0;
  }
  const StateSnapshot final_state = res.blew_up ? engine.good_state() : engine.current_state(ls.step, ls.t);
  res.state_digest = state_digest(final_state);
  // The components of the final state, found once for the fragment statistics and the account.
  const Components pieces = find_components(model, final_state);
  const FragmentStats burst = analyse_fragments(model, final_state, pieces, fo);
  {
    const std::vector<CrackPoint> cracks = crack_points(model, final_state.rupture_mask);
    const Box box = specimen_box(model);
    res.failure_band_width = failure_band_width(model, box);
    if (!cracks.empty()) res.failure_band = find_failure_band(cracks, box, res.failure_band_width);
  }
  if (sfut && ls.release.done && !res.blew_up && !ls.release_cell_strain.empty()) {
    const EngineCheckpoint end = engine.checkpoint(ls.step, ls.t);
    const CellAccounts at{ls.release_cell_strain, ls.release_cell_rupture, ls.release_cell_friction, {}};
    CellAccounts now{cell_strain_energy(model, final_state, cs.grain_boundary, end.crack_faces),
                     end.rupture_energy, end.friction, ls.peak_cell_strain};
    raise_to(now.peak_strain, now.strain);  // the end state too (it need not be a sample)
    res.flying = flying_energy(model, final_state, pieces, fo, at, now);
  }
  if (out.files()) {
    if (res.flying) write_flying_energy_csv(out.path("fragments.csv"), *res.flying);
    write_state(out.path(res.blew_up ? "last_good_state.h5" : "final_state.h5"), model, final_state);
    if (!res.blew_up && !res.interrupted_by) out.event("end");
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  res.figures = run_figures(cs, res, burst);
  if (out.files())
    write_summary(out.path("summary.json"), cs, res, burst, mesh.num_tri(), mesh.num_quad(),
                  kernel_concurrency());
}

}  // namespace gbdvib
