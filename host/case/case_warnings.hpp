// Warnings about a valid case that will quietly not measure what its user most likely wants:
// printed by `gbdvib run` and `gbdvib check` before any work, never an error.
#pragma once
#include <string>
#include <vector>

#include "host/case/case_spec.hpp"

namespace gbdvib {

// The fraction of the rupture stress the platen's stress wave may reach before the loading is
// taken as far above quasi-static (case_warnings.cpp says why).
constexpr double kQuasiStaticWaveFraction = 0.1;

// One line per warning, without the "warning: " prefix:
//  - the platen velocity: its stress wave ρ c v (c = √(E/ρ), per mineral) above
//    kQuasiStaticWaveFraction of the stress at the bonds' rupture strain, E ε_r;
//  - the approach's speed: its stress wave ρ c v_a above kQuasiStaticWaveFraction of
//    loading.approach_stress_MPa;
//  - an SFUT whose sfut.reference_summary is a UCS run on another mesh (size, element,
//    algorithm or mesh file) than this case's.
std::vector<std::string> case_warnings(const CaseSpec& cs);

// The raw text of "key"'s value in the "section" object of `resolved_case` in a summary.json
// (a number as written, a string without its quotes); "" when it has none.
std::string resolved_case_value(const std::string& summary_json, const std::string& section, const std::string& key);

}  // namespace gbdvib
