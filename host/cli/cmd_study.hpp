// `gbdvib study STUDY.toml [--out DIR] [--dry-run] [--shard K/N] [--tables]`: a parameter study over a base case, its runs
// one after another in this process, finished runs skipped (host/study/study.hpp).
#pragma once
#include <string>

namespace gbdvib {

// Loads and validates the study (a CaseError propagates: the caller prints its lines, exit 2).
// --dry-run prints the plan and which runs are finished, and runs nothing. Otherwise starts
// Kokkos unless it is running, runs the study into out_dir (empty: out/study/<name>) and returns
// 0 when every run completed, 1 when one failed or blew up, 128 + signal when interrupted.
// shard "K/N" (empty: all): this process runs the runs K, K + N, … (1-based) and writes the
// tables from every finished or failed row; a bad K/N is exit 2 before anything. tables_only
// (--tables): runs nothing and starts no Kokkos, writes the tables from the rows on disk and
// returns 0, failed rows among them or not.
int cmd_study(const std::string& study_path, const std::string& out_dir, bool dry_run, const std::string& shard = "",
              bool tables_only = false);

}  // namespace gbdvib
