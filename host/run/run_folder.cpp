#include "host/run/run_folder.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "host/case/case_file.hpp"

namespace gbdvib {
namespace fs = std::filesystem;
namespace {

// The fixed names (host/run/run.cpp, host/cli/cmd_pictures.cpp, scripts/plot_curves.py, host/study/study.cpp).
const char* const kNames[] = {"timeseries.csv", "summary.json", "final_state.h5", "last_good_state.h5",
                              "snapshots.h5", "snapshots.xdmf", "snapshots_reference.xdmf", "checkpoint.h5", "animation.mp4",
                              "curves.png", "row.toml", "fragments.csv"};

bool digits(const std::string& s, std::size_t from, std::size_t n) {
  if (s.size() < from + n) return false;
  return std::all_of(s.begin() + from, s.begin() + from + n, [](char c) { return std::isdigit((unsigned char)c); });
}

// The name without the ".tmp" of an atomic write that did not finish.
std::string finished_name(std::string n) {
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) n.resize(n.size() - 4);
  return n;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// failure_<event>_<9 digits>.png (host/pictures/failure_picture.cpp failure_picture_name).
bool failure_picture(const std::string& n) {
  return n.rfind("failure_", 0) == 0 && ends_with(n, ".png") && n.size() >= 8 + 1 + 10 + 4 &&
         n[n.size() - 14] == '_' && digits(n, n.size() - 13, 9);
}

// frames/frame_<5 digits>.png (host/cli/cmd_pictures.cpp).
bool frame_picture(const std::string& n) {
  return n.size() == 15 && n.rfind("frame_", 0) == 0 && digits(n, 6, 5) && ends_with(n, ".png");
}

bool own_name(const std::string& file) {
  const std::string n = finished_name(file);
  return std::find(std::begin(kNames), std::end(kNames), n) != std::end(kNames) || failure_picture(n);
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  const bool same = fs::equivalent(a, b, ec);
  return !ec && same;
}

}  // namespace

std::vector<fs::path> run_files(const std::string& dir) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && own_name(e.path().filename().string())) found.push_back(e.path());
  const fs::path frames = fs::path(dir) / "frames";
  if (fs::is_directory(frames, ec))
    for (const fs::directory_entry& e : fs::directory_iterator(frames, ec))
      if (e.is_regular_file(ec) && frame_picture(finished_name(e.path().filename().string()))) found.push_back(e.path());
  std::sort(found.begin(), found.end());
  return found;
}

void remove_run_files(const std::string& dir) {
  for (const fs::path& p : run_files(dir)) {
    std::error_code ec;
    if (!fs::remove(p, ec) && ec) throw std::runtime_error(p.string() + ": cannot remove it: " + ec.message());
  }
  std::error_code ec;
  const fs::path frames = fs::path(dir) / "frames";
  if (fs::is_directory(frames, ec) && fs::is_empty(frames, ec)) fs::remove(frames, ec);
}

void claim_run_folder(const std::string& dir, bool overwrite, const std::string& restart) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw CaseError({"--out " + dir + ": exists and is not a folder; give a folder (it is created when missing)"});
  if (!restart.empty() && same_folder(fs::path(restart).parent_path().empty() ? "." : fs::path(restart).parent_path(), dir))
    return;  // continuing the run that is there
  const std::vector<fs::path> files = run_files(dir);
  if (files.empty()) return;
  if (overwrite) {
    remove_run_files(dir);
    return;
  }
  std::string names;
  for (std::size_t k = 0; k < files.size() && k < 3; ++k)
    names += (k ? ", " : "") + fs::relative(files[k], dir, ec).string();
  if (files.size() > 3) names += " and " + std::to_string(files.size() - 3) + " more";
  throw CaseError({"--out " + dir + ": holds another run (" + names +
                   "); give --overwrite to replace it (only gbdvib's own files there are removed, others stay), "
                   "or another --out"});
}

}  // namespace gbdvib
