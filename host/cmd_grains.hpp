// `gbdvib grains CASE.toml [--set ...] [--out DIR]`: the microstructure of a grain case alone,
// without running it: DIR/grains.h5 + DIR/grains.xdmf (ParaView) and DIR/grains.png, and its
// statistics on the terminal.
#pragma once
#include <string>
#include <vector>

namespace gbdvib {

// Loads the case (a CaseError propagates: the caller prints its lines), meshes it, builds the
// grain model and writes the three files to out_dir (empty: out/<case name>). Throws
// std::runtime_error naming the file for a case without [[minerals]]. Returns 0.
int cmd_grains(const std::string& case_path, const std::vector<std::string>& sets, std::string out_dir);

}  // namespace gbdvib
