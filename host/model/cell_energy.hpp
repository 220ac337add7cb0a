// The energy stored in each cell of a state, computed on the host from the model and the state
// alone: ½ A s² of intact bonds, ½ λ (θ − θ0)² of active angles, and the closed crack faces'
// ½ k_n s² + ½ f_s²/(k_s A_c). It is the kernels' strain energy cell by cell (an independent
// computation: the test suite compares the sum with the engine's), for accounts that need
// where the energy is, such as the energy of each fragment after the SFUT's release.
#pragma once
#include <vector>

#include "host/case/case_spec.hpp"
#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

// Per cell, in HostModel::blocks() order (J per m). crack_faces: whether ruptured bonds carry
// their crack-face law (the engine switches it on after the first rupture). Throws
// std::invalid_argument when the state does not match the model.
std::vector<double> cell_strain_energy(const HostModel& m, const StateSnapshot& st, const GrainBoundary& contact,
                                       bool crack_faces);

}  // namespace gbdvib
