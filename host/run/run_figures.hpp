// A run's headline numbers (RunResult::figures): what summary.json lists under "figures" and
// what a study tabulates, each name carrying its unit.
#pragma once
#include <vector>

#include "host/analysis/fragments.hpp"
#include "host/run/run.hpp"

namespace gbdvib {

std::vector<HeadlineFigure> run_figures(const CaseSpec& cs, const RunResult& r, const FragmentStats& burst);

}  // namespace gbdvib
