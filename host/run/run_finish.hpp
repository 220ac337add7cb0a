// The end of a run, after its time loop: the result's numbers from the loop state (the peak,
// the release, the modulus of the loading phase, the energy balance), the final state (the
// last good one after a blow-up) with its digest, its fragments and the energy of what flies;
// then fragments.csv, final_state.h5 (or last_good_state.h5), the "end" event, the headline
// figures and summary.json.
#pragma once
#include <chrono>

#include "host/analysis/fragments.hpp"
#include "host/case/case_spec.hpp"
#include "host/mesh/mesh.hpp"
#include "host/model/model.hpp"
#include "host/run/loop_state.hpp"
#include "host/run/output_schedule.hpp"
#include "kernels/engine.hpp"

namespace gbdvib {

// res holds what the loop decided (how it stopped, its steps and time, its wall time);
// t_start: when the run began (summary.json's wall time).
void finish_run(const CaseSpec& cs, const Mesh& mesh, const HostModel& model, const Engine& engine,
                LoopState& ls, OutputSchedule& out, const FragmentOptions& fo,
                std::chrono::steady_clock::time_point t_start, RunResult& res);

}  // namespace gbdvib
