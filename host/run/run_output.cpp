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
  std::fprintf(f, "  \"peak_stress_MPa\": %.9g,\n", r.peak_stress * 1e-6);
  std::fprintf(f, "  \"strain_at_peak\": %.9g,\n", r.strain_at_peak);
  std::fprintf(f, "  \"youngs_modulus_GPa\": %.9g,\n", r.youngs_modulus * 1e-9);
  std::fprintf(f, "  \"youngs_modulus_method\": %s,\n", toml_string(r.modulus_method).c_str());
  std::fprintf(f, "  \"broken_bonds\": %lld,\n", broken_bonds);
  std::fprintf(f, "  \"broken_angles\": %lld,\n", broken_angles);
  std::fprintf(f, "  \"cracks\": {\"intra_granular_tensile\": %lld, \"intra_granular_shear\": %lld, "
                  "\"inter_granular_tensile\": %lld, \"inter_granular_shear\": %lld},\n",
               last.intra_tensile, last.intra_shear, last.inter_tensile, last.inter_shear);
  if (cs.test == TestKind::sfut)
    std::fprintf(f, "  \"release\": {\"released\": %s, \"step\": %lld, \"time_s\": %.9g, \"stress_MPa\": %.9g, "
                    "\"strain\": %.9g, \"strain_energy_J_per_m\": %.9g, \"target_stress_MPa\": %.9g},\n",
                 r.release.done ? "true" : "false", r.release.step, r.release.time, r.release.stress * 1e-6,
                 r.release.strain, r.release.strain_energy, cs.sfut.release_fraction * cs.sfut.reference_ucs * 1e-6);
  std::fprintf(f, "  \"fragments\": {\"count\": %d, \"main_body_mass_kg_per_m\": %.9g, \"detached\": %d, "
                  "\"ejected\": %d, \"ejected_mass_kg_per_m\": %.9g, \"max_ejection_speed_m_s\": %.9g, "
                  "\"mean_ejection_speed_m_s\": %.9g, \"ejected_kinetic_energy_J_per_m\": %.9g, "
                  "\"ejection_speed_threshold_m_s\": %.9g, \"failure_area_mm2\": %.9g, \"failure_area_fraction\": %.9g, "
                  "\"tensile_cracks\": %lld, \"shear_cracks\": %lld, \"tensile_shear_ratio\": %.9g, "
                  "\"components\": %d, \"debris\": %d, \"debris_mass_kg_per_m\": %.9g, "
                  "\"flying_mass_kg_per_m\": %.9g, \"flying_kinetic_energy_J_per_m\": %.9g, "
                  "\"crater_area_mm2\": %.9g, \"crater_depth_mm\": %.9g},\n",
               b.fragments, b.main_body_mass, b.detached, b.ejected, b.ejected_mass, b.max_ejection_speed,
               b.mean_ejection_speed, b.ejected_kinetic_energy, cs.sfut.ejection_speed, b.failure_area * 1e6,
               b.failure_area_fraction, b.tensile_cracks, b.shear_cracks, b.tensile_shear_ratio, b.components,
               b.debris, b.debris_mass, b.flying_mass, b.flying_kinetic_energy, b.crater_area * 1e6,
               b.crater_depth * 1e3);
  std::fprintf(f, "  \"figures\": {");
  for (std::size_t k = 0; k < r.figures.size(); ++k)
    std::fprintf(f, "%s\"%s\": %.9g", k ? ", " : "", r.figures[k].name.c_str(), r.figures[k].value);
  std::fprintf(f, "},\n");
  std::fprintf(f, "  \"cells\": %zu,\n  \"triangles\": %zu,\n  \"quads\": %zu,\n", r.cells, num_tri, num_quad);
  std::fprintf(f, "  \"nodes\": %zu,\n", r.nodes);
  std::fprintf(f, "  \"mesh_algorithm\": \"%s\",\n  \"mesh_orientation_order\": %.4f,\n",
               cs.mesh_file.empty() ? (cs.mesh_algorithm == MeshAlgorithm::delaunay ? "delaunay" : "frontal") : "file",
               r.mesh_orientation_order);
  std::fprintf(f, "  \"steps\": %lld,\n", r.steps);
  // The time of the state the summary describes: the last row's (which is the final step's) for
  // a completed run, the checkpoint's for an interrupted one (rows are sampled), the last good
  // sample's after a blow-up.
  std::fprintf(f, "  \"simulated_time_s\": %.9g,\n", r.blew_up ? last.time : r.time);
  std::fprintf(f, "  \"dt_s\": %.9g,\n  \"dt_bound_s\": %.9g,\n", r.dt, r.dt_bound);
  std::fprintf(f, "  \"angle_kernel\": %s,\n", r.angle_kernel ? "true" : "false");
  std::fprintf(f, "  \"energy_J_per_m\": {\"external_work\": %.9g, \"strain\": %.9g, \"kinetic\": %.9g, "
                  "\"damping\": %.9g, \"rupture\": %.9g},\n", last.W, last.U, last.K, last.D, last.R);
  std::fprintf(f, "  \"energy_balance_relative_error\": %.6g,\n", r.balance_error);
  std::fprintf(f, "  \"wall_time_s\": %.6g,\n  \"time_loop_wall_s\": %.6g,\n", r.wall_s, r.loop_wall_s);
  std::fprintf(f, "  \"cell_steps_per_s\": %.6g,\n",
               r.loop_wall_s > 0 ? double(r.cells) * double(r.steps) / r.loop_wall_s : 0.0);
  std::fprintf(f, "  \"threads\": %d,\n", threads);
  std::fprintf(f, "  \"state_digest\": %s,\n", toml_string(r.state_digest).c_str());
  std::fprintf(f, "  \"resolved_case\": %s\n}\n", cs.resolved_json.empty() ? "{}" : cs.resolved_json.c_str());
  std::fclose(f);
  file.commit();
}

}  // namespace gbdvib
