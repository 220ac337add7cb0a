// A state on disk (HDF5): reference mesh, current positions, velocities and rupture masks of
// one step, written atomically (temporary file, then rename) so a crash never leaves half a
// file. Used for the final state and for the last good state after a blow-up; its datasets of
// the state are the checkpoint's as well (host/run/checkpoint.cpp), written by one function.
#pragma once
#include <string>

#include "kernels/engine.hpp"
#include "host/model/model.hpp"

namespace gbdvib {

class H5Writer;
class H5Reader;

void write_state(const std::string& path, const HostModel& model, const StateSnapshot& s);

// Reads back what write_state wrote (tests, restarts).
StateSnapshot read_state(const std::string& path);

// The datasets of one step's state that the final state and the checkpoint both hold: x, y
// (m), vx, vy (m/s), broken (the rupture mask per cell), shear_force (the crack faces', N/m).
// Given `reference` (the final state, which is read without its case) the file also gets the
// step, the time and the reference mesh: step, time, x0, y0 before, the cells between the
// velocities and the masks, the order it has always had (the same state, the same bytes). A
// checkpoint passes none: its mesh is its case's, its step and time are in its engine record.
void write_state_datasets(H5Writer& w, const StateSnapshot& s, const HostModel* reference);
// Reads those datasets back into s (not the step and time). A missing one means the file is
// not a `kind` ("<path>: not a <kind> (no dataset <name>)").
void read_state_datasets(const H5Reader& r, StateSnapshot& s, const char* kind);

}  // namespace gbdvib
