// The state file: what write_state writes, read_state reads back bit for bit, and the file
// appears whole or not at all.
#include <gtest/gtest.h>

#include <filesystem>

#include "host/io/state_file.hpp"
#include "tests/support/test_util.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;

TEST(StateFile, RoundTripIsBitwise) {
  const Mesh mesh = mesh_rectangle(0.010, 0.006, 0.001, CellShape::quad);
  const HostModel m = model_of(mesh, material(0.2));
  StateSnapshot s = perturbed(m, 1e-5, 11);
  s.step = 1234;
  s.time = 5.5e-4;
  for (std::size_t n = 0; n < s.vx.size(); ++n) s.vx[n] = 1e-3 * double(n) - 0.3;
  for (std::size_t c = 0; c < s.rupture_mask.size(); ++c) s.rupture_mask[c] = std::uint32_t(c * 2654435761u);
  s.shear_force.assign(m.quad.ncell * 6, 0.0);
  for (std::size_t k = 0; k < s.shear_force.size(); ++k) s.shear_force[k] = 1.0 / (k + 1.0);
  const auto dir = std::filesystem::temp_directory_path() / "gbdvib_state_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "state.h5").string();
  write_state(path, m, s);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const StateSnapshot r = read_state(path);
  EXPECT_EQ(r.step, s.step);
  EXPECT_EQ(r.time, s.time);
  EXPECT_EQ(r.x, s.x);
  EXPECT_EQ(r.y, s.y);
  EXPECT_EQ(r.vx, s.vx);
  EXPECT_EQ(r.vy, s.vy);
  EXPECT_EQ(r.rupture_mask, s.rupture_mask);
  EXPECT_EQ(r.shear_force, s.shear_force);
  std::filesystem::remove_all(dir);
}

TEST(StateFile, UnwritableFolderThrowsAndLeavesNothing) {
  const Mesh mesh = mesh_rectangle(0.004, 0.004, 0.001, CellShape::triangle);
  const HostModel m = model_of(mesh, material(0.2));
  const StateSnapshot s = perturbed(m, 0.0, 1);
  EXPECT_THROW(write_state("/nonexistent-folder/state.h5", m, s), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-folder/state.h5.tmp"));
}
