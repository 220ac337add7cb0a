// A run's output folder (host/run/run_folder.hpp): every file a run writes is one of gbdvib's own,
// foreign files are never counted or removed, a folder holding a run is refused unless
// --overwrite, and a restart into its own folder is not.
#include <gtest/gtest.h>

#include <algorithm>

#include "host/case/case_file.hpp"
#include "host/run/run.hpp"
#include "host/run/run_folder.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
using gbdvib::testing::TempDir;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const std::vector<fs::path>& files, const fs::path& dir) {
  std::vector<std::string> n;
  for (const fs::path& p : files) n.push_back(fs::relative(p, dir).string());
  std::sort(n.begin(), n.end());
  return n;
}

std::vector<fs::path> everything_below(const fs::path& dir) {
  std::vector<fs::path> all;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) all.push_back(e.path());
  return all;
}

// A folder with a run's files, the unfinished temporaries of some, and foreign files that
// look like them.
void plant(const TempDir& d) {
  for (const char* f : {"timeseries.csv", "summary.json", "checkpoint.h5", "checkpoint.h5.tmp", "row.toml",
                        "failure_end_000001234.png", "failure_post_peak_000000050.png.tmp", "curves.png",
                        "frames/frame_00003.png", "animation.mp4"})
    gbdvib::testing::write(d.path / f, "x");
  for (const char* f : {"notes.txt", "run.log", "grains.png", "failure_sketch.png", "summary.json.bak",
                        "frames/my_frame.png", "frame_00001.png"})
    gbdvib::testing::write(d.path / f, "mine");
}

}  // namespace

TEST(RunFolder, EveryFileARunWritesIsItsOwn) {
  // Events, interval snapshots, pictures and a checkpoint: every kind of file a run writes.
  TempDir d("run_folder_all");
  const CaseSpec cs = load_case(std::string(GBDVIB_SOURCE_DIR) + "/cases/ucs_homogeneous.toml",
                                {"geometry.height_mm=10", "geometry.thickness_mm=5", "mesh.size_mm=1",
                                 "stop.steps=40", "output.progress=false", "output.pictures=true",
                                 "output.snapshot_events=true", "output.snapshot_every_steps=20",
                                 "output.checkpoint_every_steps=20"});
  RunOptions opt;
  opt.out_dir = d.path.string();
  opt.quiet = true;
  run_case(cs, opt);
  const std::vector<std::string> written = names(everything_below(d.path), d.path);
  ASSERT_GE(written.size(), 7u);  // timeseries, summary, final state, snapshots .h5/.xdmf, checkpoint, a picture
  EXPECT_TRUE(std::any_of(written.begin(), written.end(), [](const std::string& n) { return n.rfind("failure_end_", 0) == 0; }));
  EXPECT_EQ(names(run_files(opt.out_dir), d.path), written);
}

TEST(RunFolder, OnlyGbdvibsOwnFilesAreCountedAndRemoved) {
  TempDir d("run_folder_own");
  plant(d);
  EXPECT_EQ(names(run_files(d.path.string()), d.path),
            (std::vector<std::string>{"animation.mp4", "checkpoint.h5", "checkpoint.h5.tmp", "curves.png",
                                      "failure_end_000001234.png", "failure_post_peak_000000050.png.tmp",
                                      "frames/frame_00003.png", "row.toml", "summary.json", "timeseries.csv"}));
  remove_run_files(d.path.string());
  EXPECT_EQ(names(everything_below(d.path), d.path),
            (std::vector<std::string>{"failure_sketch.png", "frame_00001.png", "frames/my_frame.png", "grains.png",
                                      "notes.txt", "run.log", "summary.json.bak"}));
}

TEST(RunFolder, AFolderHoldingARunIsRefusedUnlessOverwrite) {
  TempDir d("run_folder_claim");
  const std::string dir = d.path.string();
  claim_run_folder(dir + "/new", false, "");  // missing: fine, nothing made
  EXPECT_FALSE(fs::exists(d.path / "new"));
  gbdvib::testing::write(d.path / "notes.txt", "mine");
  claim_run_folder(dir, false, "");  // foreign files alone: not a run
  plant(d);
  try {
    claim_run_folder(dir, false, "");
    FAIL() << "a folder holding a run was taken";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.lines.size(), 1u);
    EXPECT_NE(e.lines[0].find("--out " + dir + ": holds another run (animation.mp4, checkpoint.h5, "
                              "checkpoint.h5.tmp and 7 more)"), std::string::npos) << e.lines[0];
    EXPECT_NE(e.lines[0].find("--overwrite"), std::string::npos);
  }
  EXPECT_EQ(run_files(dir).size(), 10u);  // refused: nothing removed

  // A restart from the checkpoint that is there continues that run: nothing refused or removed;
  // from a checkpoint elsewhere the folder is another run's.
  claim_run_folder(dir, false, dir + "/checkpoint.h5");
  EXPECT_EQ(run_files(dir).size(), 10u);
  EXPECT_THROW(claim_run_folder(dir, false, dir + "/../elsewhere/checkpoint.h5"), CaseError);

  claim_run_folder(dir, true, "");
  EXPECT_TRUE(run_files(dir).empty());
  EXPECT_TRUE(fs::exists(d.path / "notes.txt"));
  EXPECT_TRUE(fs::exists(d.path / "frames/my_frame.png"));

  gbdvib::testing::write(d.path / "a_file", "x");
  EXPECT_THROW(claim_run_folder(dir + "/a_file", true, ""), CaseError);  // not a folder
}
