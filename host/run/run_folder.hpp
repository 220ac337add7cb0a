// A run's output folder: which of its files are gbdvib's, whether --out already holds a run,
// and clearing that run (only its own files) for --overwrite or a study's fresh run.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace gbdvib {

// The files in `dir` that gbdvib writes for a run, as the code names them: gbdvib run's
// timeseries.csv, summary.json, final_state.h5, last_good_state.h5, snapshots.h5/.xdmf,
// checkpoint.h5 and failure_<event>_<step>.png; gbdvib pictures' frames/frame_NNNNN.png and
// animation.mp4; scripts/plot_curves.py's curves.png; a study's or a calibration's row.toml; each
// also as the "<name>.tmp" its atomic writer leaves when killed. Not a calibration's run.log
// nor gbdvib grains' grains.* (written about the case, not the run), nor anything else.
std::vector<std::filesystem::path> run_files(const std::string& dir);

// Removes run_files(dir), then frames/ if that leaves it empty; every other file stays.
void remove_run_files(const std::string& dir);

// Before `gbdvib run` does any work: a folder holding another run's files is refused (CaseError,
// exit 2) unless `overwrite`, which removes them. A --restart from a checkpoint in `dir` continues
// the run that is there: nothing is refused or removed. `dir` that is not a folder is refused.
void claim_run_folder(const std::string& dir, bool overwrite, const std::string& restart);

}  // namespace gbdvib
