// `gbdvib grains CASE.toml [--set ...] [--out DIR]`: the microstructure of a grain case alone,
// without running it: DIR/grains.h5 + DIR/grains.xdmf (ParaView), DIR/grains.png (the ideal
// grains), DIR/grains_mesh.png (the ideal grains beside the meshed ones), its statistics with the
// grain-size distribution on the terminal and in DIR/grains_statistics.txt, and per grain its
// ideal and meshed sizes in DIR/grain_sizes.csv.
#pragma once
#include <string>
#include <vector>

namespace gbdvib {

// Loads the case (a CaseError propagates: the caller prints its lines), meshes it, builds the
// grain model and writes the files to out_dir (empty: out/<case name>). Throws
// std::runtime_error naming the file for a case without [[minerals]]. Returns 0.
int cmd_grains(const std::string& case_path, const std::vector<std::string>& sets, std::string out_dir);

}  // namespace gbdvib
