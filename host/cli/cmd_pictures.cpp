// `gbdvib pictures`: failure pictures of the event snapshots, frames of all snapshots and the
// animation (ffmpeg, run as a child process) from a run's snapshots.h5.
#include "host/cli/cmd_pictures.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "host/analysis/failure_band.hpp"
#include "host/case/atomic_file.hpp"
#include "host/pictures/failure_picture.hpp"
#include "host/pictures/picture_inset.hpp"
#include "host/io/snapshots.hpp"

namespace gbdvib {
namespace {

namespace fs = std::filesystem;

// The first executable `name` on PATH, or empty.
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const std::string dir = end > start ? p.substr(start, end - start) : ".";
    const std::string cand = dir + "/" + name;
    if (::access(cand.c_str(), X_OK) == 0 && fs::is_regular_file(cand)) return cand;
    start = end + 1;
  }
  return {};
}

// Runs a program with its arguments (no shell) and returns its exit status (-1: not run).
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The run's folder name: the title's case name when the file does not name it.
std::string folder_name(const std::string& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int cmd_pictures(const std::string& run_dir, const PicturesOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!fs::is_directory(run_dir))
    throw std::runtime_error(run_dir + ": no such run folder (pictures takes the folder a run wrote, holding snapshots.h5)");
  const std::string h5 = (fs::path(run_dir) / "snapshots.h5").string();
  if (!fs::exists(h5))
    throw std::runtime_error(h5 + ": no such file (a run writes it when the case asks for snapshots: "
                                  "[output] snapshot_every_steps, snapshot_every_strain or snapshot_events)");
  if (o.every < 1) throw std::invalid_argument("pictures: --every must be 1 or more");
  const ColourBy colour_by = parse_colour_by(o.colour_by);
  if (o.cracks_only && colour_by != ColourBy::mineral)
    throw std::invalid_argument(std::string("pictures: --cracks-only colours no cells, so it takes no --colour-by (") +
                                o.colour_by + ")");
  const std::string out_dir = o.out.empty() ? run_dir : o.out;
  fs::create_directories(out_dir);
  const SnapshotReader r(h5);
  const std::vector<SnapshotEntry>& e = r.entries();
  if (e.empty()) throw std::runtime_error(h5 + ": the file holds no snapshot yet");
  const HostModel& m = r.model();
  FailurePictureOptions po;
  po.width_px = o.width_px;
  po.magnification = o.magnification;
  po.case_name = r.case_name().empty() ? folder_name(run_dir) : r.case_name();
  po.colour_by = colour_by;
  po.cracks_only = o.cracks_only;
  po.fragments.speed_threshold = o.ejection_speed;
  // the failure band as the run drew it: snapshots.h5 keeps the grains, hence the same width
  po.band_width = failure_band_width(m, specimen_box(m));
  std::size_t events = 0;
  for (const SnapshotEntry& s : e) events += s.meta.event != "interval";
  std::printf("pictures: %s: %zu snapshots (%zu events), steps %lld to %lld, t %.4g to %.4g ms; %zu cells, %zu nodes; "
              "colour %s, into %s/\n",
              h5.c_str(), e.size(), events, e.front().step, e.back().step, e.front().time * 1e3,
              e.back().time * 1e3, m.num_cells(), m.num_nodes(), o.cracks_only ? "cracks only" : colour_by_name(colour_by),
              out_dir.c_str());

  // failure pictures, each in its own view
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (e[i].meta.event == "interval") continue;
    const StateSnapshot st = r.state(i);
    const std::string name = failure_picture_name(e[i].meta.event, e[i].step);
    draw_failure_png((fs::path(out_dir) / name).string(), m, st, e[i].meta, po);
    std::printf("  %s: step %lld, t %.4g ms, strain %.4f %%, stress %.2f MPa\n", name.c_str(), e[i].step, e[i].time * 1e3,
                100 * e[i].meta.strain, e[i].meta.stress * 1e-6);
  }

  // frames, all in the view of the last snapshot (the most deformed) so that they line up
  const fs::path frames = fs::path(out_dir) / "frames";
  fs::create_directories(frames);
  for (const auto& f : fs::directory_iterator(frames)) {
    const std::string n = f.path().filename().string();
    if (n.rfind("frame_", 0) == 0 && f.path().extension() == ".png") fs::remove(f.path());
  }
  std::vector<std::size_t> pick;
  for (std::size_t i = 0; i < e.size(); ++i)
    if (i % std::size_t(o.every) == 0 || i + 1 == e.size()) pick.push_back(i);
  po.view = failure_view(m, r.state(e.size() - 1), o.magnification);
  po.band_width = 0;  // frames show the cracks as they come, without a band of each frame
  // one colour scale for all frames: the largest value over them
  if (is_scalar(colour_by)) {
    po.scale_top = 0;
    for (std::size_t i : pick) po.scale_top = std::max(po.scale_top, scale_top(colour_by, cell_values(m, r.state(i), colour_by)));
  }
  // the inset from the run's time series (a run without one, e.g. a copied snapshots.h5, gets none)
  StressStrainCurve curve;
  const std::string csv = (fs::path(run_dir) / "timeseries.csv").string();
  if (o.inset && fs::exists(csv)) {
    curve = read_stress_strain(csv);
    po.curve = &curve;
    std::printf("  frames: stress-strain inset from %s (%zu rows)\n", csv.c_str(), curve.strain.size());
  } else if (o.inset) {
    std::printf("  frames: no stress-strain inset (no %s)\n", csv.c_str());
  }
  const auto tf = std::chrono::steady_clock::now();
  std::size_t shown = 0;
  for (std::size_t k = 0; k < pick.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", k);
    draw_failure_png((frames / name).string(), m, r.state(pick[k]), e[pick[k]].meta, po);
    if (10 * (k + 1) / pick.size() > shown || k + 1 == pick.size()) {
      shown = 10 * (k + 1) / pick.size();
      std::printf("  frames: %zu of %zu (%.0f %%), %.1f s\n", k + 1, pick.size(), 100.0 * (k + 1) / pick.size(),
                  seconds_since(tf));
      std::fflush(stdout);
    }
  }
  std::printf("  frames in %s/ (frame_00000.png to frame_%05zu.png)\n", frames.string().c_str(), pick.size() - 1);

  if (!o.animation) {
    std::printf("pictures: done in %.1f s (no animation: --no-animation)\n", seconds_since(t0));
    return 0;
  }
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    std::fprintf(stderr,
                 "gbdvib: pictures: ffmpeg is not on PATH, so no animation.mp4 (the PNGs are written); install it "
                 "(Debian: apt-get install ffmpeg) or pass --no-animation\n");
    return 1;
  }
  const std::string mp4 = (fs::path(out_dir) / "animation.mp4").string();
  AtomicFile file(mp4, "the animation");
  const int rc = run_program({ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate",
                              std::to_string(o.frames_per_s), "-i", (frames / "frame_%05d.png").string(), "-vf",
                              "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                              "-f", "mp4", file.tmp()});
  if (rc != 0) {
    std::fprintf(stderr, "gbdvib: pictures: %s failed (exit status %d), so no animation.mp4 (the PNGs are written)\n",
                 ffmpeg.c_str(), rc);
    return 1;
  }
  file.commit();
  std::printf("  animation.mp4: %zu frames at %d frames/s (%.1f s), %.2f MB\n", pick.size(), o.frames_per_s,
              double(pick.size()) / o.frames_per_s, fs::file_size(mp4) / 1e6);
  std::printf("pictures: done in %.1f s\n", seconds_since(t0));
  return 0;
}

}  // namespace gbdvib
