#include "host/run/run_output.hpp"

#include <stdexcept>

#include "host/case/atomic_file.hpp"
#include "host/case/text_file.hpp"
#include "host/version.hpp"

namespace gbdvib {

SeriesWriter::SeriesWriter(const std::string& path) {
  if (path.empty()) return;
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot write the time series");
  std::fprintf(f_,
               "time_s,axial_strain,axial_stress_MPa,broken_bonds,broken_angles,"
               "strain_energy_J_per_m,kinetic_energy_J_per_m,external_work_J_per_m,"
               "damping_dissipation_J_per_m,rupture_energy_J_per_m,balance_residual_J_per_m,"
               "intra_tensile,intra_shear,inter_tensile,inter_shear,phase,broken_cells,"
               "ejected_fragments,ejected_mass_kg_per_m,ejected_kinetic_energy_J_per_m,"
               "flying_kinetic_energy_J_per_m\n");
}

SeriesWriter::~SeriesWriter() {
  if (f_) std::fclose(f_);
}

void SeriesWriter::row(const SeriesRow& r) {
  if (!f_) return;
  std::fprintf(f_, "%.9e,%.9e,%.9e,%lld,%lld,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%lld,%lld,%lld,%lld,%s,%lld,%lld,%.9e,%.9e,%.9e\n",
               r.time, r.strain, r.stress * 1e-6, r.broken_bonds, r.broken_angles, r.U, r.K, r.W, r.D, r.R,
               r.W - (r.U + r.K + r.D + r.R), r.intra_tensile, r.intra_shear, r.inter_tensile, r.inter_shear,
               phase_name(r.phase), r.broken_cells, r.ejected_fragments, r.ejected_mass, r.ejected_kinetic_energy,
               r.flying_kinetic_energy);
}

void SeriesWriter::flush() {
  if (f_) std::fflush(f_);
}

void write_summary(const std::string& path, const CaseSpec& cs, const RunResult& r, const FragmentStats& b,
                   std::size_t num_tri, std::size_t num_quad, int threads) {
  AtomicFile file(path, "the summary");
  std::FILE* f = std::fopen(file.tmp().c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the summary");
  const SeriesRow last = r.series.empty() ? SeriesRow{} : r.series.back();
  // Every number through json_number: a figure that is not finite is null, never nan or inf.
  const auto num = [](double x, const char* format = "%.9g") { return json_number(x, format); };
  std::fprintf(f, "{\n");
  const long long broken_bonds = last.broken_bonds, broken_angles = last.broken_angles;
  std::fprintf(f, "  \"status\": %s,\n",
               toml_string(r.blew_up ? "blow-up" : r.interrupted_by ? "interrupted" : "completed").c_str());
  std::fprintf(f, "  \"test\": %s,\n", toml_string(test_name(cs.test)).c_str());
  std::fprintf(f, "  \"gbdvib_version\": %s,\n  \"source_commit\": %s,\n", toml_string(version()).c_str(),
               toml_string(source_commit()).c_str());
  if (!r.restarted_from.empty()) std::fprintf(f, "  \"restarted_from\": %s,\n", toml_string(r.restarted_from).c_str());
  std::fprintf(f, "  \"stop_reason\": %s,\n", toml_string(r.stop_reason).c_str());
  if (r.blew_up) std::fprintf(f, "  \"diagnosis\": %s,\n", toml_string(r.diagnosis).c_str());
  std::fprintf(f, "  \"peak_stress_MPa\": %s,\n", num(r.peak_stress * 1e-6).c_str());
  std::fprintf(f, "  \"strain_at_peak\": %s,\n", num(r.strain_at_peak).c_str());
  std::fprintf(f, "  \"youngs_modulus_GPa\": %s,\n", num(r.youngs_modulus * 1e-9).c_str());
  std::fprintf(f, "  \"youngs_modulus_method\": %s,\n", toml_string(r.modulus_method).c_str());
  std::fprintf(f, "  \"broken_bonds\": %lld,\n", broken_bonds);
  std::fprintf(f, "  \"broken_angles\": %lld,\n", broken_angles);
  std::fprintf(f, "  \"cracks\": {\"intra_granular_tensile\": %lld, \"intra_granular_shear\": %lld, "
                  "\"inter_granular_tensile\": %lld, \"inter_granular_shear\": %lld},\n",
               last.intra_tensile, last.intra_shear, last.inter_tensile, last.inter_shear);
  if (cs.test == TestKind::sfut)
    std::fprintf(f, "  \"release\": {\"released\": %s, \"step\": %lld, \"time_s\": %s, \"stress_MPa\": %s, "
                    "\"strain\": %s, \"strain_energy_J_per_m\": %s, \"target_stress_MPa\": %s},\n",
                 r.release.done ? "true" : "false", r.release.step, num(r.release.time).c_str(),
                 num(r.release.stress * 1e-6).c_str(), num(r.release.strain).c_str(),
                 num(r.release.strain_energy).c_str(),
                 num(cs.sfut.release_fraction * cs.sfut.reference_ucs * 1e-6).c_str());
  if (cs.approach_velocity > 0)
    std::fprintf(f, "  \"approach\": {\"velocity_m_s\": %s, \"until_stress_MPa\": %s, \"ended\": %s, \"step\": %lld, "
                    "\"time_s\": %s, \"stress_MPa\": %s, \"strain\": %s, \"broken_bonds\": %lld},\n",
                 num(cs.approach_velocity).c_str(), num(cs.approach_stress * 1e-6).c_str(),
                 r.approach.done ? "true" : "false", r.approach.step, num(r.approach.time).c_str(),
                 num(r.approach.stress * 1e-6).c_str(), num(r.approach.strain).c_str(), r.approach.broken_bonds);
  std::fprintf(f, "  \"fragments\": {\"count\": %d, \"main_body_mass_kg_per_m\": %s, \"detached\": %d, "
                  "\"ejected\": %d, \"ejected_mass_kg_per_m\": %s, \"max_ejection_speed_m_s\": %s, "
                  "\"mean_ejection_speed_m_s\": %s, \"ejected_kinetic_energy_J_per_m\": %s, "
                  "\"ejection_speed_threshold_m_s\": %s, \"failure_area_mm2\": %s, \"failure_area_fraction\": %s, "
                  "\"tensile_cracks\": %lld, \"shear_cracks\": %lld, \"tensile_shear_ratio\": %s, "
                  "\"components\": %d, \"debris\": %d, \"debris_mass_kg_per_m\": %s, "
                  "\"flying_mass_kg_per_m\": %s, \"flying_kinetic_energy_J_per_m\": %s, "
                  "\"crater_area_mm2\": %s, \"crater_depth_mm\": %s, \"crater_height_mm\": %s, "
                  "\"crater_cell_depth_mm\": %s, \"crater_fill\": %s, \"crater_apex_fraction\": %s},\n",
               b.fragments, num(b.main_body_mass).c_str(), b.detached, b.ejected, num(b.ejected_mass).c_str(),
               num(b.max_ejection_speed).c_str(), num(b.mean_ejection_speed).c_str(),
               num(b.ejected_kinetic_energy).c_str(), num(cs.sfut.ejection_speed).c_str(),
               num(b.failure_area * 1e6).c_str(), num(b.failure_area_fraction).c_str(), b.tensile_cracks,
               b.shear_cracks, num(b.tensile_shear_ratio).c_str(), b.components, b.debris, num(b.debris_mass).c_str(),
               num(b.flying_mass).c_str(), num(b.flying_kinetic_energy).c_str(), num(b.crater_area * 1e6).c_str(),
               num(b.crater_depth * 1e3).c_str(), num(b.crater_height * 1e3).c_str(),
               num(b.crater_cell_depth * 1e3).c_str(), num(b.crater_fill).c_str(),
               num(b.crater_apex_fraction).c_str());
  std::fprintf(f, "  \"figures\": {");
  for (std::size_t k = 0; k < r.figures.size(); ++k)
    std::fprintf(f, "%s\"%s\": %s", k ? ", " : "", r.figures[k].name.c_str(), num(r.figures[k].value).c_str());
  std::fprintf(f, "},\n");
  std::fprintf(f, "  \"cells\": %zu,\n  \"triangles\": %zu,\n  \"quads\": %zu,\n", r.cells, num_tri, num_quad);
  std::fprintf(f, "  \"nodes\": %zu,\n", r.nodes);
  std::fprintf(f, "  \"mesh_algorithm\": \"%s\",\n  \"mesh_orientation_order\": %s,\n",
               cs.mesh_file.empty() ? (cs.mesh_algorithm == MeshAlgorithm::delaunay ? "delaunay" : "frontal") : "file",
               num(r.mesh_orientation_order, "%.4f").c_str());
  std::fprintf(f, "  \"steps\": %lld,\n", r.steps);
  // The time of the state the summary describes: the last row's (which is the final step's) for
  // a completed run, the checkpoint's for an interrupted one (rows are sampled), the last good
  // sample's after a blow-up.
  std::fprintf(f, "  \"simulated_time_s\": %s,\n", num(r.blew_up ? last.time : r.time).c_str());
  std::fprintf(f, "  \"dt_s\": %s,\n  \"dt_bound_s\": %s,\n", num(r.dt).c_str(), num(r.dt_bound).c_str());
  std::fprintf(f, "  \"angle_kernel\": %s,\n", r.angle_kernel ? "true" : "false");
  std::fprintf(f, "  \"energy_J_per_m\": {\"external_work\": %s, \"strain\": %s, \"kinetic\": %s, "
                  "\"damping\": %s, \"rupture\": %s},\n",
               num(last.W).c_str(), num(last.U).c_str(), num(last.K).c_str(), num(last.D).c_str(), num(last.R).c_str());
  std::fprintf(f, "  \"energy_balance_relative_error\": %s,\n", num(r.balance_error, "%.6g").c_str());
  std::fprintf(f, "  \"wall_time_s\": %s,\n  \"time_loop_wall_s\": %s,\n", num(r.wall_s, "%.6g").c_str(),
               num(r.loop_wall_s, "%.6g").c_str());
  std::fprintf(f, "  \"cell_steps_per_s\": %s,\n",
               num(r.loop_wall_s > 0 ? double(r.cells) * double(r.steps) / r.loop_wall_s : 0.0, "%.6g").c_str());
  std::fprintf(f, "  \"threads\": %d,\n", threads);
  std::fprintf(f, "  \"state_digest\": %s,\n", toml_string(r.state_digest).c_str());
  std::fprintf(f, "  \"resolved_case\": %s\n}\n", cs.resolved_json.empty() ? "{}" : cs.resolved_json.c_str());
  std::fclose(f);
  // On disk before it replaces the previous one, like the checkpoint: the run's record (a study
  // reads a finished run from it) is the old one or the whole new one after a crash.
  file.commit(/*durable=*/true);
}

}  // namespace gbdvib
