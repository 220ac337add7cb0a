#include "host/run/run_figures.hpp"

#include <algorithm>
#include <cmath>

namespace gbdvib {

std::vector<HeadlineFigure> run_figures(const CaseSpec& cs, const RunResult& r, const FragmentStats& b) {
  const SeriesRow last = r.series.empty() ? SeriesRow{} : r.series.back();
  std::vector<HeadlineFigure> f;
  if (cs.test == TestKind::confined_compression) f.push_back({"confining_pressure_MPa", cs.confining_pressure * 1e-6});
  f.push_back({"peak_stress_MPa", r.peak_stress * 1e-6});
  f.push_back({"strain_at_peak", r.strain_at_peak});
  f.push_back({"youngs_modulus_GPa", r.youngs_modulus * 1e-9});
  f.push_back({"broken_bonds", double(last.broken_bonds)});
  // With a fast approach: the bonds broken before the platen slowed, which should be none.
  if (cs.approach_velocity > 0) f.push_back({"approach_broken_bonds", double(r.approach.broken_bonds)});
  f.push_back({"broken_angles", double(last.broken_angles)});
  f.push_back({"intra_granular_tensile", double(last.intra_tensile)});
  f.push_back({"intra_granular_shear", double(last.intra_shear)});
  f.push_back({"inter_granular_tensile", double(last.inter_tensile)});
  f.push_back({"inter_granular_shear", double(last.inter_shear)});
  // Crack onset (the paper's sections 3.2–3.3): the axial stress at the first sample holding a
  // crack of the class, over the peak stress; 1 when there is none. Samples are
  // output.sample_every steps apart, so the onset is read at most that many steps late.
  const auto onset = [&](auto&& cracks) {
    for (const SeriesRow& row : r.series)
      if (cracks(row) > 0) return r.peak_stress > 0 ? row.stress / r.peak_stress : 0.0;
    return 1.0;
  };
  // The same onsets read where the class holds 1 % of the cracks it has at the peak (the sample
  // of the largest stress; at least one crack): the paper reads its onsets from crack pictures
  // (Figs. 5-6, "observed"), where the first isolated bond of some 10^4 interface cells is not
  // seen; the first crack is the tail of the local stresses and comes earlier the more bonds a
  // specimen has (docs/model.md, "Crack onset"). Both readings are written; neither is tuned.
  const auto onset_1pct = [&](auto&& cracks) {
    std::size_t at_peak = 0;
    for (std::size_t i = 1; i < r.series.size(); ++i)
      if (r.series[i].stress > r.series[at_peak].stress) at_peak = i;
    if (r.series.empty() || cracks(r.series[at_peak]) <= 0) return 1.0;
    const double need = std::max(1.0, std::ceil(0.01 * double(cracks(r.series[at_peak]))));
    for (std::size_t i = 0; i <= at_peak; ++i)
      if (double(cracks(r.series[i])) >= need) return r.peak_stress > 0 ? r.series[i].stress / r.peak_stress : 0.0;
    return 1.0;
  };
  const auto all_cracks = [](const SeriesRow& w) { return w.broken_bonds + w.broken_angles; };
  const auto inter = [](const SeriesRow& w) { return w.inter_tensile + w.inter_shear; };
  const auto intra = [](const SeriesRow& w) { return w.intra_tensile + w.intra_shear; };
  f.push_back({"onset_first_crack_fraction", onset(all_cracks)});
  f.push_back({"onset_inter_granular_fraction", onset(inter)});
  f.push_back({"onset_intra_granular_fraction", onset(intra)});
  f.push_back({"onset_1pct_cracks_fraction", onset_1pct(all_cracks)});
  f.push_back({"onset_1pct_inter_granular_fraction", onset_1pct(inter)});
  f.push_back({"onset_1pct_intra_granular_fraction", onset_1pct(intra)});
  f.push_back({"tensile_shear_ratio", b.tensile_shear_ratio});
  f.push_back({"failure_area_mm2", b.failure_area * 1e6});
  f.push_back({"failure_area_fraction", b.failure_area_fraction});
  f.push_back({"fragments", double(b.fragments)});
  // The failure pattern in numbers (docs/model.md, "Failure band"): the band of two grain
  // diameters that holds the most cracks; zeros when nothing broke.
  const FailureBand band = r.failure_band.value_or(FailureBand{});
  f.push_back({"failure_band_width_mm", r.failure_band_width * 1e3});
  f.push_back({"failure_band_angle_deg", band.angle_deg});
  f.push_back({"failure_band_share", band.share});
  f.push_back({"failure_band_area_fraction", band.area_fraction});
  f.push_back({"failure_band_coverage", band.coverage});
  f.push_back({"failure_band_height_fraction", band.height_fraction});
  if (cs.test == TestKind::sfut) {
    double max_ke = 0.0, max_flying_ke = 0.0;
    for (const SeriesRow& row : r.series) {
      max_ke = std::max(max_ke, row.ejected_kinetic_energy);
      max_flying_ke = std::max(max_flying_ke, row.flying_kinetic_energy);
    }
    f.push_back({"release_stress_MPa", r.release.stress * 1e-6});
    f.push_back({"release_strain", r.release.strain});
    f.push_back({"release_strain_energy_J_per_m", r.release.strain_energy});
    f.push_back({"ejected_fragments", double(b.ejected)});
    f.push_back({"ejected_mass_kg_per_m", b.ejected_mass});
    f.push_back({"max_ejection_speed_m_s", b.max_ejection_speed});
    f.push_back({"mean_ejection_speed_m_s", b.mean_ejection_speed});
    f.push_back({"ejected_kinetic_energy_J_per_m", b.ejected_kinetic_energy});
    f.push_back({"max_ejected_kinetic_energy_J_per_m", max_ke});
    const auto of_release_U = [&](double e) { return r.release.strain_energy > 0 ? e / r.release.strain_energy : 0.0; };
    f.push_back({"ejected_kinetic_energy_ratio", of_release_U(b.ejected_kinetic_energy)});
    // What flies (docs/model.md, "Fragments and burst figures"): debris apart from fragments,
    // every node moving out whatever it is bonded to, the crater, fragments by size.
    f.push_back({"debris_count", double(b.debris)});
    f.push_back({"debris_mass_kg_per_m", b.debris_mass});
    f.push_back({"debris_kinetic_energy_J_per_m", b.debris_kinetic_energy});
    f.push_back({"ejected_debris", double(b.ejected_debris)});
    f.push_back({"ejected_debris_mass_kg_per_m", b.ejected_debris_mass});
    f.push_back({"flying_mass_kg_per_m", b.flying_mass});
    f.push_back({"flying_kinetic_energy_J_per_m", b.flying_kinetic_energy});
    f.push_back({"max_flying_kinetic_energy_J_per_m", max_flying_ke});
    f.push_back({"flying_kinetic_energy_ratio", of_release_U(b.flying_kinetic_energy)});
    f.push_back({"crater_area_mm2", b.crater_area * 1e6});
    f.push_back({"crater_depth_mm", b.crater_depth * 1e3});
    f.push_back({"crater_height_mm", b.crater_height * 1e3});
    f.push_back({"crater_cell_depth_mm", b.crater_cell_depth * 1e3});
    f.push_back({"crater_fill", b.crater_fill});
    f.push_back({"crater_apex_fraction", b.crater_apex_fraction});
    f.push_back({"largest_ejected_fragment_mass_kg_per_m", b.largest_ejected_mass});
    f.push_back({"largest_ejected_fragment_nodes", double(b.largest_ejected_nodes)});
    f.push_back({"largest_ejected_fragment_area_mm2", b.largest_ejected_area * 1e6});
    f.push_back({"largest_ejected_fragment_speed_m_s", b.largest_ejected_speed});
    f.push_back({"ejected_small_fragments", double(b.ejected_small)});
    f.push_back({"ejected_large_fragments", double(b.ejected_large)});
    f.push_back({"mean_ejection_speed_small_m_s", b.mean_speed_small});
    f.push_back({"mean_ejection_speed_large_m_s", b.mean_speed_large});
    f.push_back({"mean_ejection_speed_debris_m_s", b.mean_speed_debris});
    f.push_back({"size_class_grain_area_mm2", b.grain_area * 1e6});
    if (const FlyingEnergy* e = r.flying ? &*r.flying : nullptr) {
      // The energy of what flies (docs/model.md): pieces moving out, and how many carry more
      // kinetic energy than the cells touching them held at the release or at a sample since.
      f.push_back({"flying_pieces", double(int(e->pieces.size()))});
      f.push_back({"flying_pieces_unexplained", double(e->unexplained)});
      f.push_back({"flying_fragments_unexplained", double(e->unexplained_fragments)});
      f.push_back({"flying_max_kinetic_over_reach", e->max_ratio});
      f.push_back({"flying_pieces_kinetic_energy_J_per_m", e->kinetic});
      f.push_back({"flying_pieces_reach_at_release_J_per_m", e->reach_at_release});
      f.push_back({"flying_pieces_reach_peak_J_per_m", e->reach_peak});
    }
  }
  f.push_back({"energy_balance_error", r.balance_error});
  f.push_back({"steps", double(r.steps)});
  f.push_back({"wall_time_s", r.wall_s});
  return f;
}

}  // namespace gbdvib
