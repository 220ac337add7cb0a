// A state on disk (HDF5): reference mesh, current positions, velocities and rupture masks of
// one step, written atomically (temporary file, then rename) so a crash never leaves half a
// file. Used for the final state and for the last good state after a blow-up.
#pragma once
#include <string>

#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

void write_state(const std::string& path, const HostModel& model, const StateSnapshot& s);

// Reads back what write_state wrote (tests, restarts).
StateSnapshot read_state(const std::string& path);

}  // namespace gbdvib
