#include "host/case/case_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gbdvib {
namespace {

// A platen moving at v sends a stress wave of ρ c v into the specimen (c = √(E/ρ), the bar's
// P-wave speed). Quasi-static loading needs the stress to be nearly uniform along the specimen
// when it starts to crack, that is ρ c v well below the stress at the bonds' rupture strain,
// E ε_r: their ratio v / (c ε_r) is also the number of P-wave transits of the specimen that the
// loading takes to reach ε_r, inverted. Above 1/10 (fewer than ten transits to the first
// ruptures; the ends' stresses then differ by more than about a tenth) the peak and the modulus
// grow with the platen velocity: a dynamic test, not a strength.
// The materials of a case: its minerals, or its one material.
std::vector<Material> materials_of(const CaseSpec& cs) {
  return cs.has_grains() ? cs.minerals : std::vector<Material>{cs.material};
}

std::string strain_rate_warning(const CaseSpec& cs) {
  const std::vector<Material> mats = materials_of(cs);
  const Material* worst = nullptr;
  double worst_ratio = 0.0;
  for (const Material& m : mats) {
    const double c = std::sqrt(m.E / m.rho);
    const double ratio = cs.platen_velocity / (c * m.eps_r);
    if (ratio > worst_ratio) worst_ratio = ratio, worst = &m;
  }
  if (!worst || worst_ratio <= kQuasiStaticWaveFraction) return "";
  const Material& m = *worst;
  const double c = std::sqrt(m.E / m.rho);
  char b[900];
  std::snprintf(b, sizeof b,
                "loading.platen_velocity_m_s = %.4g: a strain rate of %.3g /s, far above quasi-static: its stress wave "
                "rho c v = %.3g MPa (%s: c = sqrt(E/rho) = %.0f m/s) is %.0f %% of the stress at the bonds' rupture "
                "strain, E eps_r = %.3g MPa (the loading reaches eps_r in %.1f P-wave transits of the specimen); above "
                "%.0f %% the specimen is not in equilibrium when it starts to crack and its peak and modulus grow with "
                "the velocity. At most %.3g m/s keeps it below that",
                cs.platen_velocity, cs.platen_velocity / cs.height, m.rho * c * cs.platen_velocity * 1e-6,
                m.name.c_str(), c, 100 * worst_ratio, m.E * m.eps_r * 1e-6, 1.0 / worst_ratio,
                100 * kQuasiStaticWaveFraction, kQuasiStaticWaveFraction * c * m.eps_r);
  return b;
}

// The approach (loading.approach_velocity_m_s) is elastic only if its own stress wave, ρ c v_a,
// is small beside the stress it loads to: above kQuasiStaticWaveFraction of approach_stress_MPa
// the specimen is not in equilibrium when the platen slows, and the slow-down's wave may crack it.
std::string approach_wave_warning(const CaseSpec& cs) {
  if (!(cs.approach_velocity > 0) || !(cs.approach_stress > 0)) return "";
  const std::vector<Material> mats = materials_of(cs);
  double wave = 0.0;  // Pa, the stiffest mineral's
  for (const Material& m : mats) wave = std::max(wave, m.rho * std::sqrt(m.E / m.rho) * cs.approach_velocity);
  if (wave <= kQuasiStaticWaveFraction * cs.approach_stress) return "";
  char b[500];
  std::snprintf(b, sizeof b,
                "loading.approach_velocity_m_s = %.4g: its stress wave rho c v = %.3g MPa is %.0f %% of "
                "loading.approach_stress_MPa = %.4g; above %.0f %% the specimen is not in equilibrium when the platen "
                "slows. At most %.3g m/s keeps it below that",
                cs.approach_velocity, wave * 1e-6, 100 * wave / cs.approach_stress, cs.approach_stress * 1e-6,
                100 * kQuasiStaticWaveFraction, kQuasiStaticWaveFraction * cs.approach_stress / wave * cs.approach_velocity);
  return b;
}

// The SFUT releases its face at a fraction of the reference UCS; a UCS depends on the mesh (the
// model's strength changes with the cell size, docs/performance.md), so a reference from
// another mesh releases at another fraction of this specimen's strength than asked. The
// specimen's geometry may differ (the paper's reference is a standard UCS specimen).
std::string reference_mesh_warning(const CaseSpec& cs) {
  if (cs.test != TestKind::sfut || cs.sfut.reference_summary.empty()) return "";
  std::ifstream in(cs.sfut.reference_summary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string ref = ss.str();
  const std::string self = "{\"resolved_case\": " + cs.resolved_json + "}";
  if (ref.find("\"resolved_case\"") == std::string::npos)
    return "sfut.reference_summary = " + cs.sfut.reference_summary +
           ": holds no resolved_case, so the mesh its UCS was measured on is unknown (a UCS depends on the mesh)";
  std::string differ;
  for (const char* key : {"size_mm", "element", "algorithm", "file", "file_unit_m"}) {
    const std::string a = resolved_case_value(ref, "mesh", key), b = resolved_case_value(self, "mesh", key);
    if (a != b) differ += std::string(differ.empty() ? "" : ", ") + "mesh." + key + " " + (a.empty() ? "?" : a) +
                          " there, " + (b.empty() ? "\"\"" : b) + " here";
  }
  if (differ.empty()) return "";
  return "sfut.reference_summary = " + cs.sfut.reference_summary + ": its UCS was measured on another mesh (" +
         differ + "); the model's strength depends on the mesh, so the face is released at another fraction of "
         "this specimen's strength than sfut.release_fraction";
}

}  // namespace

std::string resolved_case_value(const std::string& j, const std::string& section, const std::string& key) {
  const std::size_t rc = j.find("\"resolved_case\":");
  if (rc == std::string::npos) return "";
  const std::size_t sec = j.find("\"" + section + "\": {", rc);
  if (sec == std::string::npos) return "";
  const std::size_t end = j.find('}', sec);  // the sections are flat objects
  const std::string k = "\"" + key + "\": ";
  std::size_t at = j.find(k, sec);
  if (at == std::string::npos || at > end) return "";
  at += k.size();
  if (j[at] == '"') {
    std::string v;
    for (std::size_t i = at + 1; i < j.size() && j[i] != '"'; ++i) v += j[i] == '\\' && i + 1 < j.size() ? j[++i] : j[i];
    return v;
  }
  const std::size_t stop = j.find_first_of(",}", at);
  return j.substr(at, stop == std::string::npos ? std::string::npos : stop - at);
}

std::vector<std::string> case_warnings(const CaseSpec& cs) {
  std::vector<std::string> w;
  for (const std::string& s : {strain_rate_warning(cs), approach_wave_warning(cs), reference_mesh_warning(cs)})
    if (!s.empty()) w.push_back(s);
  return w;
}

}  // namespace gbdvib
