// `gbdvib grains`: the HDF5 file read back dataset by dataset, the XDMF's data items checked
// against it, the picture's size and colours, no temporary files left, and the command's
// refusal of a homogeneous case.
#include <cairo.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "host/cli/cmd_grains.hpp"
#include "host/model/grain_model.hpp"
#include "host/grains/grain_stats.hpp"
#include "host/io/grains_output.hpp"
#include "host/pictures/picture.hpp"
#include "tests/support/grain_test_case.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
using gbdvib::testing::TempDir;
using gbdvib::testing::Built;
using gbdvib::testing::build_grains;
using gbdvib::testing::small_case;
namespace fs = std::filesystem;

namespace {

// ---- HDF5 reading (C API) ----

struct H5File {
  hid_t id;
  explicit H5File(const std::string& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
};

std::vector<hsize_t> dims_of(hid_t file, const std::string& name) {
  const hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (ds < 0) return {};
  const hid_t sp = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> d(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(sp, d.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(ds);
  return d;
}

template <class T>
std::vector<T> read(hid_t file, const std::string& name, hid_t type, std::vector<hsize_t>* dims = nullptr) {
  const std::vector<hsize_t> d = dims_of(file, name);
  if (dims) *dims = d;
  hsize_t n = 1;
  for (hsize_t k : d) n *= k;
  std::vector<T> v(d.empty() ? 0 : n);
  const hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (ds >= 0 && !v.empty()) {
    EXPECT_GE(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name;
  }
  if (ds >= 0) H5Dclose(ds);
  return v;
}
std::vector<double> read_d(hid_t f, const std::string& n, std::vector<hsize_t>* d = nullptr) {
  return read<double>(f, n, H5T_NATIVE_DOUBLE, d);
}
std::vector<int> read_i(hid_t f, const std::string& n, std::vector<hsize_t>* d = nullptr) {
  return read<int>(f, n, H5T_NATIVE_INT, d);
}

std::string unit_of(hid_t file, const std::string& name) {
  const hid_t ds = H5Oopen(file, name.c_str(), H5P_DEFAULT);
  if (ds < 0 || H5Aexists(ds, "unit") <= 0) {
    if (ds >= 0) H5Oclose(ds);
    return "";
  }
  const hid_t a = H5Aopen(ds, "unit", H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  H5Oclose(ds);
  s.resize(std::strlen(s.c_str()));
  return s;
}

herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::set<std::string>*>(data)->insert(std::string("/") + name);
  return 0;
}
std::set<std::string> datasets_in(hid_t file) {
  std::set<std::string> names;
#if H5_VERSION_GE(1, 12, 0)
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect_dataset, &names, H5O_INFO_BASIC);
#else
  H5Ovisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect_dataset, &names);
#endif
  return names;
}

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// ---- shared model ----


const Built& tri_case() {
  static const Built b = [] {
    return build_grains(small_case());
  }();
  return b;
}

// A quad mesh with every other quad split into two triangles: both shapes in one mesh.
Built mixed_case() {
  Built r;
  r.cs = small_case(CellShape::quad);
  const Mesh q = mesh_rectangle(r.cs.thickness, r.cs.height, r.cs.mesh_size, CellShape::quad);
  r.mesh.x = q.x;
  r.mesh.y = q.y;
  for (std::size_t c = 0; c < q.num_quad(); ++c) {
    const int* n = &q.quad[4 * c];
    if (c % 2) {
      r.mesh.quad.insert(r.mesh.quad.end(), n, n + 4);
    } else {
      r.mesh.tri.insert(r.mesh.tri.end(), {n[0], n[1], n[2], n[0], n[2], n[3]});
    }
  }
  r.gm = build_case_model(r.cs, r.mesh);
  return r;
}

// Every dataset of the file read back and compared with what it was written from.
void check_h5(const std::string& path, const Built& b) {
  const Mesh& mesh = b.mesh;
  const GrainModel& gm = b.gm;
  const Microstructure& g = gm.grains;
  const std::size_t nn = mesh.num_nodes(), ntri = mesh.num_tri(), nquad = mesh.num_quad(), ncell = ntri + nquad;
  const std::size_t ng = g.seed_x.size();
  const bool mixed = ntri && nquad;
  const hsize_t per = nquad ? 4 : 3;
  H5File f(path);
  ASSERT_GE(f.id, 0) << path;

  std::set<std::string> expected = {"/mesh/nodes",       "/mesh/cells",         "/mesh/cell_shape",
                                    "/cells/mineral",    "/cells/grain",        "/cells/interface",
                                    "/cells/interface_bonds", "/nodes/grain",   "/grains/seed",
                                    "/grains/mineral",   "/grains/area",        "/grains/polygon_offsets",
                                    "/grains/polygon_vertices", "/minerals/name", "/minerals/fraction_target",
                                    "/minerals/fraction"};
  if (mixed) expected.insert("/mesh/mixed");
  const std::set<std::string> present = datasets_in(f.id);
  EXPECT_EQ(present, expected);
  for (const std::string& n : present) EXPECT_FALSE(unit_of(f.id, n).empty()) << n << " has no unit";
  EXPECT_EQ(unit_of(f.id, "/mesh/nodes"), "m");
  EXPECT_EQ(unit_of(f.id, "/grains/seed"), "m");
  EXPECT_EQ(unit_of(f.id, "/grains/area"), "m2");

  std::vector<hsize_t> d;
  const std::vector<double> xy = read_d(f.id, "/mesh/nodes", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{nn, 2}));
  for (std::size_t n = 0; n < nn; ++n) {
    ASSERT_EQ(xy[2 * n], mesh.x[n]);
    ASSERT_EQ(xy[2 * n + 1], mesh.y[n]);
  }
  const std::vector<int> cells = read_i(f.id, "/mesh/cells", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ncell, per}));
  const std::vector<int> shape = read_i(f.id, "/mesh/cell_shape", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ncell}));
  for (std::size_t c = 0; c < ncell; ++c) {
    const bool tri = c < ntri;
    ASSERT_EQ(shape[c], tri ? 3 : 4);
    for (std::size_t a = 0; a < per; ++a) {
      const int want = tri ? (a < 3 ? mesh.tri[3 * c + a] : -1) : mesh.quad[4 * (c - ntri) + a];
      ASSERT_EQ(cells[c * per + a], want) << "cell " << c << " node " << a;
    }
  }
  if (mixed) {
    const std::vector<int> list = read_i(f.id, "/mesh/mixed", &d);
    ASSERT_EQ(d, (std::vector<hsize_t>{4 * ntri + 5 * nquad}));
    EXPECT_EQ(list[0], 4);
    EXPECT_EQ(list[4 * ntri], 5);
    EXPECT_EQ(list[4 * ntri + 1], mesh.quad[0]);
  }

  // the cell fields against the model's blocks
  const std::vector<int> mineral = read_i(f.id, "/cells/mineral", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ncell}));
  const std::vector<int> grain = read_i(f.id, "/cells/grain", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ncell}));
  const std::vector<std::uint8_t> iface = read<std::uint8_t>(f.id, "/cells/interface", H5T_NATIVE_UINT8, &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ncell}));
  const std::vector<int> ibonds = read_i(f.id, "/cells/interface_bonds", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ncell}));
  std::size_t n_iface = 0;
  const HostModel& m = gm.model;
  for (std::size_t c = 0; c < ncell; ++c) {
    const bool tri = c < ntri;
    const int* nd = tri ? &mesh.tri[3 * c] : &mesh.quad[4 * (c - ntri)];
    const int N = tri ? 3 : 4;
    std::set<int> gs;
    for (int a = 0; a < N; ++a) gs.insert(m.node_grain[nd[a]]);
    ASSERT_EQ(iface[c], gs.size() > 1 ? 1 : 0) << "cell " << c;
    ASSERT_EQ(grain[c], m.node_grain[nd[0]]);
    ASSERT_EQ(mineral[c], g.grain_mineral[grain[c]]);
    int across = 0;  // bonds joining two grains (every node pair of the cell is bonded)
    for (int a = 0; a < N; ++a)
      for (int bb = a + 1; bb < N; ++bb) across += m.node_grain[nd[a]] != m.node_grain[nd[bb]];
    ASSERT_EQ(ibonds[c], across) << "cell " << c;
    n_iface += iface[c];
  }
  EXPECT_EQ(n_iface, m.num_interface_cells());
  EXPECT_GT(n_iface, 0u);

  EXPECT_EQ(read_i(f.id, "/nodes/grain", &d), m.node_grain);
  EXPECT_EQ(d, (std::vector<hsize_t>{nn}));
  const std::vector<double> seed = read_d(f.id, "/grains/seed", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ng, 2}));
  for (std::size_t i = 0; i < ng; ++i) {
    ASSERT_EQ(seed[2 * i], g.seed_x[i]);
    ASSERT_EQ(seed[2 * i + 1], g.seed_y[i]);
  }
  EXPECT_EQ(read_i(f.id, "/grains/mineral", &d), g.grain_mineral);
  EXPECT_EQ(d, (std::vector<hsize_t>{ng}));
  EXPECT_EQ(read_d(f.id, "/grains/area", &d), g.grain_area);
  EXPECT_EQ(d, (std::vector<hsize_t>{ng}));
  const std::vector<int> off = read_i(f.id, "/grains/polygon_offsets", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{ng + 1}));
  const std::vector<double> verts = read_d(f.id, "/grains/polygon_vertices", &d);
  ASSERT_EQ(d, (std::vector<hsize_t>{hsize_t(off.back()), 2}));
  for (std::size_t i = 0; i < ng; ++i) {
    ASSERT_EQ(std::size_t(off[i + 1] - off[i]), g.poly_x[i].size());
    for (std::size_t k = 0; k < g.poly_x[i].size(); ++k) {
      ASSERT_EQ(verts[2 * (off[i] + k)], g.poly_x[i][k]);
      ASSERT_EQ(verts[2 * (off[i] + k) + 1], g.poly_y[i][k]);
    }
  }

  // minerals: names, target and measured fractions
  {
    const hid_t ds = H5Dopen2(f.id, "/minerals/name", H5P_DEFAULT);
    ASSERT_GE(ds, 0);
    const hid_t t = H5Dget_type(ds);
    const std::size_t len = H5Tget_size(t);
    ASSERT_EQ(dims_of(f.id, "/minerals/name"), (std::vector<hsize_t>{3}));
    std::vector<char> buf(3 * len);
    H5Dread(ds, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    H5Tclose(t);
    H5Dclose(ds);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::string(&buf[k * len]), b.cs.minerals[k].name);
  }
  EXPECT_EQ(read_d(f.id, "/minerals/fraction_target"), b.cs.mineral_fractions);
  const GrainStats st = grain_statistics(g, 3, b.cs.thickness, b.cs.height);
  EXPECT_EQ(read_d(f.id, "/minerals/fraction"), st.fractions);
}

// Every DataItem of the XDMF names a dataset of the .h5 with the dimensions it states; the
// topology and attribute counts agree with the mesh.
void check_xdmf(const std::string& xdmf_path, const std::string& h5_path, const Built& b, const char* topology) {
  const std::string x = slurp(xdmf_path);
  ASSERT_FALSE(x.empty());
  EXPECT_NE(x.find("<Xdmf"), std::string::npos);
  EXPECT_NE(x.find("GridType=\"Uniform\""), std::string::npos);
  EXPECT_NE(x.find(std::string("TopologyType=\"") + topology + "\""), std::string::npos);
  EXPECT_NE(x.find("NumberOfElements=\"" + std::to_string(b.mesh.num_cells()) + "\""), std::string::npos);
  EXPECT_NE(x.find("GeometryType=\"XY\""), std::string::npos);
  H5File f(h5_path);
  ASSERT_GE(f.id, 0);
  std::map<std::string, std::string> centers;  // attribute name + center → path
  int items = 0;
  for (std::size_t p = x.find("<DataItem"); p != std::string::npos; p = x.find("<DataItem", p + 1)) {
    const std::size_t end_tag = x.find('>', p), close = x.find("</DataItem>", p);
    ASSERT_NE(end_tag, std::string::npos);
    ASSERT_NE(close, std::string::npos);
    const std::string tag = x.substr(p, end_tag - p);
    const std::size_t dpos = tag.find("Dimensions=\"");
    ASSERT_NE(dpos, std::string::npos) << tag;
    const std::string dims_text = tag.substr(dpos + 12, tag.find('"', dpos + 12) - dpos - 12);
    std::vector<hsize_t> dims;
    std::istringstream ds(dims_text);
    for (hsize_t v; ds >> v;) dims.push_back(v);
    EXPECT_NE(tag.find("Format=\"HDF\""), std::string::npos) << tag;
    const std::string ref = x.substr(end_tag + 1, close - end_tag - 1);
    const std::size_t colon = ref.find(':');
    ASSERT_NE(colon, std::string::npos) << ref;
    EXPECT_EQ(ref.substr(0, colon), "grains.h5");
    const std::string path = ref.substr(colon + 1);
    EXPECT_EQ(dims_of(f.id, path), dims) << path << " (XDMF says " << dims_text << ")";
    ++items;
  }
  // topology + geometry + 4 cell attributes + 1 node attribute
  EXPECT_EQ(items, 7);
  for (const char* a : {"mineral", "grain", "interface", "interface_bonds"})
    EXPECT_NE(x.find(std::string("<Attribute Name=\"") + a + "\" AttributeType=\"Scalar\" Center=\"Cell\""),
              std::string::npos)
        << a;
  EXPECT_NE(x.find("<Attribute Name=\"grain\" AttributeType=\"Scalar\" Center=\"Node\""), std::string::npos);
  // well-formed XML, where a Python is at hand to say so
  if (fs::exists("/usr/bin/python3")) {
    const std::string cmd = "/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; "
                            "r = E.parse(sys.argv[1]).getroot(); sys.exit(0 if r.tag == 'Xdmf' else 1)\" '" +
                            xdmf_path + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << xdmf_path << " does not parse as XML";
  }
}

}  // namespace

TEST(GrainsOutput, H5RoundTripTriangles) {
  const Built& b = tri_case();
  TempDir dir("grains_h5_tri");
  write_grains_h5(dir / "grains.h5", b.mesh, b.gm, b.cs);
  check_h5(dir / "grains.h5", b);
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(GrainsOutput, H5IsReproducible) {
  const Built& b = tri_case();
  TempDir dir("grains_h5_repro");
  write_grains_h5(dir / "a.h5", b.mesh, b.gm, b.cs);
  sleep(1);  // a time stamp would differ now
  write_grains_h5(dir / "b.h5", b.mesh, b.gm, b.cs);
  const std::string a = slurp(dir / "a.h5"), c = slurp(dir / "b.h5");
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == c) << "the same grains gave different file bytes";
}

// Writes the .h5 and .xdmf of `b` into a fresh folder and checks both against the model.
static void write_and_check(const Built& b, const char* folder, const char* topology) {
  TempDir dir(folder);
  write_grains_h5(dir / "grains.h5", b.mesh, b.gm, b.cs);
  write_grains_xdmf(dir / "grains.xdmf", "grains.h5", b.mesh, b.gm);
  check_h5(dir / "grains.h5", b);
  check_xdmf(dir / "grains.xdmf", dir / "grains.h5", b, topology);
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(GrainsOutput, H5RoundTripQuadsAndMixed) {
  const Built q = build_grains(small_case(CellShape::quad));
  ASSERT_EQ(q.mesh.num_tri(), 0u);
  write_and_check(q, "grains_h5_quad", "Quadrilateral");
  const Built mx = mixed_case();
  ASSERT_GT(mx.mesh.num_tri(), 0u);
  ASSERT_GT(mx.mesh.num_quad(), 0u);
  write_and_check(mx, "grains_h5_mixed", "Mixed");
}

TEST(GrainsOutput, XdmfItemsMatchTheH5) {
  const Built& b = tri_case();
  TempDir dir("grains_xdmf");
  write_grains_h5(dir / "grains.h5", b.mesh, b.gm, b.cs);
  write_grains_xdmf(dir / "grains.xdmf", "grains.h5", b.mesh, b.gm);
  check_xdmf(dir / "grains.xdmf", dir / "grains.h5", b, "Triangle");
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(GrainsOutput, MineralColoursAreDistinct) {
  for (int a = 0; a < 16; ++a)
    for (int b = a + 1; b < 16; ++b) {
      const auto ca = mineral_colour(a), cb = mineral_colour(b);
      const double d = std::fabs(ca[0] - cb[0]) + std::fabs(ca[1] - cb[1]) + std::fabs(ca[2] - cb[2]);
      EXPECT_GT(d, 0.05) << a << " vs " << b;
    }
  const auto q = mineral_colour(0), f = mineral_colour(1), bi = mineral_colour(2);
  EXPECT_GT(q[0], 0.7);                          // light grey
  EXPECT_LT(std::fabs(q[0] - q[2]), 0.05);
  EXPECT_GT(f[0], f[1] + 0.15);                  // pink: red above green
  EXPECT_LT(bi[0] + bi[1] + bi[2], 1.0);         // dark
  EXPECT_GT(bi[0], bi[2]);                       // brown
}

TEST(GrainsOutput, PictureSizeAndColours) {
  const Built& b = tri_case();
  TempDir dir("grains_png");
  const int width = 500;
  draw_grains_png(dir / "grains.png", b.mesh, b.gm, b.cs, width);
  EXPECT_FALSE(dir.has_tmp_files());
  const Frame fr = grains_picture_frame(b.cs, width);
  cairo_surface_t* s = cairo_image_surface_create_from_png((dir / "grains.png").c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int W = cairo_image_surface_get_width(s), H = cairo_image_surface_get_height(s);
  EXPECT_EQ(W, width);
  EXPECT_EQ(H, fr.height_px);
  // the specimen's aspect: 10 × 20 mm drawn twice as tall as wide
  EXPECT_NEAR((fr.bottom_px() - fr.top_px()) / (fr.right_px() - fr.left_px()), 2.0, 1e-9);
  EXPECT_GT(fr.top_px(), 0);
  EXPECT_LT(fr.bottom_px(), H);
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  auto pixel = [&](int i, int j) {
    const std::uint32_t v = *reinterpret_cast<const std::uint32_t*>(data + std::size_t(j) * stride + 4 * i);
    return std::array<int, 3>{int(v >> 16 & 255), int(v >> 8 & 255), int(v & 255)};
  };
  std::set<std::array<int, 3>> colours;
  for (int j = 0; j < H; j += 3)
    for (int i = 0; i < W; i += 3) colours.insert(pixel(i, j));
  EXPECT_GT(colours.size(), 4u) << "the picture is (nearly) one colour";

  // The grain whose seed lies deepest inside its polygon: that pixel has the mineral's colour.
  const Microstructure& g = b.gm.grains;
  int best = -1;
  double best_d = 0;
  for (std::size_t i = 0; i < g.poly_x.size(); ++i) {
    const auto &px = g.poly_x[i], &py = g.poly_y[i];
    const double sx = g.seed_x[i], sy = g.seed_y[i];
    bool inside = false;
    double dmin = 1e300;
    for (std::size_t k = 0, l = px.size() - 1; k < px.size(); l = k++) {
      if ((py[k] > sy) != (py[l] > sy) && sx < (px[l] - px[k]) * (sy - py[k]) / (py[l] - py[k]) + px[k])
        inside = !inside;
      const double ex = px[k] - px[l], ey = py[k] - py[l];
      const double t = std::clamp(((sx - px[l]) * ex + (sy - py[l]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      dmin = std::min(dmin, std::hypot(sx - px[l] - t * ex, sy - py[l] - t * ey));
    }
    if (inside && dmin > best_d) best_d = dmin, best = int(i);
  }
  ASSERT_GE(best, 0);
  ASSERT_GT(best_d * fr.px_per_m, 4.0) << "no grain is wide enough in the picture";
  const int pi = int(std::floor(fr.x_px(g.seed_x[best]))), pj = int(std::floor(fr.y_px(g.seed_y[best])));
  const std::array<double, 3> want = mineral_colour(g.grain_mineral[best]);
  const std::array<int, 3> got = pixel(pi, pj);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(got[k], std::lround(255 * want[k]), 2) << "channel " << k << " of grain " << best << " at (" << pi
                                                       << ", " << pj << ")";
  // outside the specimen, in the left margin: white
  EXPECT_EQ(pixel(1, H / 2), (std::array<int, 3>{255, 255, 255}));
  cairo_surface_destroy(s);
}

TEST(GrainsCommand, WritesItsFiles) {
  TempDir dir("grains_cmd");
  const std::string toml = dir / "tiny.toml";
  {
    std::ofstream f(toml);
    f << "[case]\nname = \"tiny\"\n[geometry]\nheight_mm = 12.0\nthickness_mm = 8.0\n[mesh]\nsize_mm = 0.5\n"
         "[grains]\nmean_size_mm = 2.0\n";
    const char* names[] = {"quartz", "feldspar", "biotite"};
    const double fr[] = {0.3, 0.45, 0.25};
    for (int k = 0; k < 3; ++k)
      f << "[[minerals]]\nname = \"" << names[k] << "\"\nE_GPa = 10.0\nmu = 0.2\ndensity_kg_m3 = 2600.0\n"
        << "eps_r = 3e-3\neps_theta = 3e-3\nfraction = " << fr[k] << "\n";
  }
  const std::string out = dir / "out";
  EXPECT_EQ(cmd_grains(toml, {}, out), 0);
  for (const char* f : {"grains.h5", "grains.xdmf", "grains.png", "grains_mesh.png", "grains_statistics.txt",
                        "grain_sizes.csv"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  // the statistics file: the distribution's counts, ideal and meshed, each add up to the grains
  std::ifstream st(out + "/grains_statistics.txt");
  std::string line;
  int rows = 0, ideal = 0, meshed = 0;
  bool in_table = false;
  while (std::getline(st, line)) {
    if (line.find("grain-size distribution") != std::string::npos) in_table = true;
    if (!in_table || line.find("D (mm)") != std::string::npos || line.find("distribution") != std::string::npos) continue;
    std::istringstream w(line);
    std::vector<std::string> words;
    for (std::string x; w >> x;) words.push_back(x);
    ASSERT_GE(words.size(), 3u) << line;
    ideal += std::stoi(words[words.size() - 2]), meshed += std::stoi(words.back()), ++rows;
  }
  std::ifstream csv(out + "/grain_sizes.csv");
  int grains = -1;  // the header
  while (std::getline(csv, line)) ++grains;
  EXPECT_EQ(rows, 9);
  EXPECT_GT(grains, 5);
  EXPECT_EQ(ideal, grains);
  EXPECT_EQ(meshed, grains);
  EXPECT_FALSE(dir.has_tmp_files());
}

TEST(GrainsCommand, HomogeneousCaseIsRefusedNamingTheFile) {
  TempDir dir("grains_cmd_homog");
  const std::string toml = dir / "plain.toml";
  {
    std::ofstream f(toml);
    f << "[geometry]\nheight_mm = 12.0\nthickness_mm = 8.0\n[mesh]\nsize_mm = 1.0\n";
  }
  try {
    cmd_grains(toml, {}, dir / "out");
    FAIL() << "a homogeneous case was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(toml), std::string::npos) << msg;
    EXPECT_NE(msg.find("needs a grain case"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}
