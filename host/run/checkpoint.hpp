// Checkpoints: the engine's whole evolving state and the time loop's own state in one HDF5
// file, written atomically (host/case/atomic_file.hpp: temporary file, fsync, rename) so that a crash
// or a kill during a write leaves the previous checkpoint as it was. A restart from it continues
// bit for bit.
#pragma once
#include <string>

#include "kernels/engine.hpp"
#include "host/run/loop_state.hpp"

namespace gbdvib {

// case_digest identifies the resolved case; a checkpoint of another case is refused.
void write_checkpoint(const std::string& path, const std::string& case_digest, const EngineCheckpoint& e,
                      const LoopState& s);
void read_checkpoint(const std::string& path, const std::string& case_digest, EngineCheckpoint& e,
                     LoopState& s);

// What a checkpoint must match to be continued: the resolved case without its [stop] and
// [output] sections (a restart may run longer, or write other output; nothing else changes).
std::string restart_digest(const std::string& resolved_toml);

}  // namespace gbdvib
