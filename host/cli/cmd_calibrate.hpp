// `gbdvib calibrate CALIBRATION.toml [--jobs K] [--out DIR] [--dry-run]`: the material's
// parameters fitted to targets, stage by stage (host/calibrate/calibrate.hpp, docs/calibration.md).
#pragma once
#include <string>

namespace gbdvib {

// Loads and validates the calibration (a CaseError propagates: the caller prints its lines,
// exit 2). --dry-run prints the plan and runs nothing. Otherwise runs it into out_dir (empty:
// out/calibrate/<name>) with `jobs` runs at once; returns 0 when it finished, 128 + signal when
// interrupted.
int cmd_calibrate(const std::string& path, const std::string& out_dir, int jobs, bool dry_run);

}  // namespace gbdvib
