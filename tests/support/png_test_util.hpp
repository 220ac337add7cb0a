// Reading back the pictures the tests draw: a PNG's pixels through Cairo, colour comparisons
// with a tolerance, a temporary file name; and the snapshot fixture, built once per test binary.
#pragma once
#include <cairo.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "tests/support/snapshot_fixture.hpp"

namespace gbdvib::testing {

inline const SnapshotFixture& fixture() {
  static const SnapshotFixture f = make_snapshot_fixture();
  return f;
}

struct Png {
  cairo_surface_t* s = nullptr;
  explicit Png(const std::string& path) : s(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(s); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;
  bool ok() const { return cairo_surface_status(s) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s); }
  int height() const { return cairo_image_surface_get_height(s); }
  std::array<double, 3> at(int i, int j) const {
    const unsigned char* row = cairo_image_surface_get_data(s) + j * cairo_image_surface_get_stride(s);
    const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(row)[i];
    return {((p >> 16) & 255) / 255.0, ((p >> 8) & 255) / 255.0, (p & 255) / 255.0};
  }
};

inline bool near(const std::array<double, 3>& a, const std::array<double, 3>& b, double tol) {
  return std::fabs(a[0] - b[0]) <= tol && std::fabs(a[1] - b[1]) <= tol && std::fabs(a[2] - b[2]) <= tol;
}

// Some pixel within r of (x, y) has colour c.
inline bool colour_near(const Png& p, double x, double y, const std::array<double, 3>& c, int r = 1, double tol = 0.04) {
  for (int j = int(y) - r; j <= int(y) + r; ++j)
    for (int i = int(x) - r; i <= int(x) + r; ++i)
      if (i >= 0 && j >= 0 && i < p.width() && j < p.height() && near(p.at(i, j), c, tol)) return true;
  return false;
}

// A name in the temporary folder, this process's own.
inline std::string temp_name(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gbdvib_test_" + name + "_" + std::to_string(::getpid()))).string();
}
inline std::string temp_png(const std::string& name) { return temp_name(name) + ".png"; }

}  // namespace gbdvib::testing
