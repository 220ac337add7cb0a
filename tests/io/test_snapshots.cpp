// The snapshot file: every dataset and attribute read back with the HDF5 C API against the
// model and the states written, chunked and compressed; the XDMF rewritten after each write;
// a resume drops the later snapshots and refuses a file of the old format; the reader gives
// back what was written, from three-component files and from two-component (old) ones; the
// XDMF's shape for ParaView (a temporal collection per block, constant block names, distinct
// times, three-component vectors, field data, legends).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/io/h5_writer.hpp"
#include "host/io/snapshots.hpp"
#include "common/cell_layout.hpp"
#include "host/io/xdmf_writer.hpp"
#include "tests/support/snapshot_fixture.hpp"
#include "tests/support/temp_dir.hpp"

using namespace gbdvib;
using namespace gbdvib::testing;
namespace fs = std::filesystem;

namespace {

const SnapshotFixture& fixture() {
  static const SnapshotFixture f = make_snapshot_fixture();
  return f;
}

// Reads a dataset with the C API; its dimensions in dims.
template <class T>
std::vector<T> read(hid_t file, const std::string& name, hid_t type, std::vector<hsize_t>& dims) {
  const hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(ds, 0) << name;
  if (ds < 0) return {};
  const hid_t space = H5Dget_space(ds);
  dims.assign(H5Sget_simple_extent_ndims(space), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  std::size_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<T> v(n);
  if (n) {
    EXPECT_GE(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name;
  }
  H5Dclose(ds);
  return v;
}

double number_attr(hid_t loc, const char* name) {
  double v = -1;
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

long long integer_attr(hid_t loc, const char* name) {
  long long v = -1;
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  H5Aread(a, H5T_NATIVE_LLONG, &v);
  H5Aclose(a);
  return v;
}

std::string string_attr(hid_t loc, const char* name) {
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  const hid_t t = H5Aget_type(a);
  std::vector<char> buf(H5Tget_size(t) + 1, '\0');
  H5Aread(a, t, buf.data());
  H5Tclose(t);
  H5Aclose(a);
  return buf.data();
}

bool chunked_and_deflated(hid_t file, const std::string& name) {
  const hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  const hid_t dcpl = H5Dget_create_plist(ds);
  bool deflate = false;
  for (int i = 0; i < H5Pget_nfilters(dcpl); ++i) {
    unsigned flags = 0;
    std::size_t n = 0;
    deflate |= H5Pget_filter2(dcpl, i, &flags, &n, nullptr, 0, nullptr, nullptr) == H5Z_FILTER_DEFLATE;
  }
  const bool chunked = H5Pget_layout(dcpl) == H5D_CHUNKED;
  H5Pclose(dcpl);
  H5Dclose(ds);
  return chunked && deflate;
}

std::string text_of(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// The snapshots an XDMF lists: its times per block (cells and bonds list the same).
std::size_t xdmf_times(const std::string& path) {
  const std::string t = text_of(path);
  EXPECT_NE(t.find("</Xdmf>"), std::string::npos) << path << " is not complete";
  const std::size_t n = count_of(t, "<Time ");
  EXPECT_EQ(n % 2, 0u) << path;
  return n / 2;
}

std::vector<std::string> snapshot_groups(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, "/snapshots", H5P_DEFAULT);
  H5G_info_t info;
  H5Gget_info(g, &info);
  std::vector<std::string> v;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[64];
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    v.push_back(name);
  }
  H5Gclose(g);
  H5Fclose(f);
  return v;
}

void write_all(const SnapshotFixture& f, SnapshotWriter& w) {
  for (std::size_t s = 0; s < f.states.size(); ++s) w.write(f.states[s], f.metas[s]);
}

}  // namespace

TEST(Snapshots, MeshGroupHoldsTheModel) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  TempDir dir("snapshots_mesh");
  {
    SnapshotWriter w(dir / "snapshots.h5", dir / "snapshots.xdmf", m);
    w.set_case_name("fixture case");
    write_all(f, w);
  }
  const hid_t file = H5Fopen((dir / "snapshots.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(string_attr(file, "case"), "fixture case");
  std::vector<hsize_t> d;
  const auto xy = read<double>(file, "/mesh/reference_positions_m", H5T_NATIVE_DOUBLE, d);
  ASSERT_EQ(d, (std::vector<hsize_t>{m.num_nodes(), 3}));
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    ASSERT_EQ(xy[3 * n], m.x[n]);
    ASSERT_EQ(xy[3 * n + 1], m.y[n]);
    ASSERT_EQ(xy[3 * n + 2], 0.0);
  }
  EXPECT_EQ(integer_attr(file, "format_version"), snapshot_format_version);
  const char* names[4] = {"/mesh/cells_tri", "/mesh/cells_quad", "/mesh/cells_tri_if", "/mesh/cells_quad_if"};
  std::vector<int> expect_mixed, expect_mineral, expect_grain, expect_bonds;
  std::vector<std::uint8_t> expect_iface, expect_bond_iface;
  std::vector<std::uint32_t> expect_mask;
  for (int k = 0; k < 4; ++k) {
    const CellBlockHost& b = *m.blocks()[k];
    const auto cells = read<int>(file, names[k], H5T_NATIVE_INT, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{b.ncell, hsize_t(b.N)})) << names[k];
    EXPECT_EQ(cells, b.nodes) << names[k];
    for (std::size_t c = 0; c < b.ncell; ++c) {
      const int* nd = &b.nodes[c * b.N];
      expect_mixed.push_back(b.N == 3 ? 4 : 5);
      expect_mixed.insert(expect_mixed.end(), nd, nd + b.N);
      expect_grain.push_back(m.node_grain[nd[0]]);
      expect_mineral.push_back(m.grain_mineral[m.node_grain[nd[0]]]);
      expect_iface.push_back(k >= 2);
      const std::uint32_t mask = k >= 2 ? b.iface[c] : 0u;
      expect_mask.push_back(mask);
      for (int e = 0; e < b.bonds_per_cell(); ++e) {
        const int i = b.N == 3 ? CellTopology<3>::bi(e) : CellTopology<4>::bi(e);
        const int j = b.N == 3 ? CellTopology<3>::bj(e) : CellTopology<4>::bj(e);
        expect_bonds.push_back(nd[i]);
        expect_bonds.push_back(nd[j]);
        // an interface bond joins two grains
        expect_bond_iface.push_back(m.node_grain[nd[i]] != m.node_grain[nd[j]]);
        ASSERT_EQ(bool(mask >> e & 1u), m.node_grain[nd[i]] != m.node_grain[nd[j]]);
      }
    }
  }
  const std::size_t nc = m.num_cells(), nb = expect_bonds.size() / 2;
  EXPECT_EQ(read<int>(file, "/mesh/block_cells", H5T_NATIVE_INT, d),
            (std::vector<int>{int(m.tri.ncell), int(m.quad.ncell), int(m.tri_if.ncell), int(m.quad_if.ncell)}));
  EXPECT_EQ(read<int>(file, "/mesh/topology_mixed", H5T_NATIVE_INT, d), expect_mixed);
  EXPECT_EQ(read<int>(file, "/mesh/cell_mineral_index", H5T_NATIVE_INT, d), expect_mineral);
  EXPECT_EQ(d, (std::vector<hsize_t>{nc}));
  EXPECT_EQ(read<int>(file, "/mesh/cell_grain_index", H5T_NATIVE_INT, d), expect_grain);
  EXPECT_EQ(read<std::uint8_t>(file, "/mesh/cell_interface_flag", H5T_NATIVE_UINT8, d), expect_iface);
  EXPECT_EQ(read<std::uint32_t>(file, "/mesh/cell_interface_bond_mask", H5T_NATIVE_UINT32, d), expect_mask);
  EXPECT_EQ(read<int>(file, "/mesh/bond_nodes", H5T_NATIVE_INT, d), expect_bonds);
  EXPECT_EQ(d, (std::vector<hsize_t>{nb, 2}));
  EXPECT_EQ(read<std::uint8_t>(file, "/mesh/bond_interface_flag", H5T_NATIVE_UINT8, d), expect_bond_iface);
  EXPECT_EQ(read<int>(file, "/mesh/node_grain_index", H5T_NATIVE_INT, d), m.node_grain);
  EXPECT_EQ(read<int>(file, "/mesh/grain_mineral_index", H5T_NATIVE_INT, d), m.grain_mineral);
  EXPECT_TRUE(chunked_and_deflated(file, "/mesh/bond_nodes"));
  H5Fclose(file);
}

TEST(Snapshots, EverySnapshotFieldReadsBack) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  TempDir dir("snapshots_fields");
  {
    SnapshotWriter w(dir / "snapshots.h5", dir / "snapshots.xdmf", m);
    write_all(f, w);
    EXPECT_EQ(w.count(), f.states.size());
  }
  const hid_t file = H5Fopen((dir / "snapshots.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::size_t nn = m.num_nodes(), nc = m.num_cells();
  for (std::size_t s = 0; s < f.states.size(); ++s) {
    const StateSnapshot& st = f.states[s];
    char gname[32];
    std::snprintf(gname, sizeof gname, "/snapshots/%06zu", s);
    const std::string g = gname;
    const hid_t grp = H5Gopen2(file, gname, H5P_DEFAULT);
    ASSERT_GE(grp, 0) << g;
    EXPECT_EQ(integer_attr(grp, "step"), st.step);
    EXPECT_EQ(number_attr(grp, "time_s"), st.time);
    EXPECT_EQ(string_attr(grp, "event"), f.metas[s].event);
    EXPECT_EQ(number_attr(grp, "strain"), f.metas[s].strain);
    EXPECT_DOUBLE_EQ(number_attr(grp, "stress_MPa"), f.metas[s].stress * 1e-6);
    H5Gclose(grp);
    std::vector<hsize_t> d;
    // three components, z = 0: ParaView's Warp By Vector and Glyph take nothing else
    const auto pos = read<double>(file, g + "/positions_m", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nn, 3}));
    const auto disp = read<double>(file, g + "/displacement_m", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nn, 3}));
    const auto vel = read<double>(file, g + "/velocity_m_s", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nn, 3}));
    for (std::size_t n = 0; n < nn; ++n) {
      ASSERT_EQ(pos[3 * n], st.x[n]);
      ASSERT_EQ(pos[3 * n + 1], st.y[n]);
      ASSERT_EQ(disp[3 * n], st.x[n] - m.x[n]);
      ASSERT_EQ(disp[3 * n + 1], st.y[n] - m.y[n]);
      ASSERT_EQ(vel[3 * n], st.vx[n]);
      ASSERT_EQ(vel[3 * n + 1], st.vy[n]);
      ASSERT_EQ(pos[3 * n + 2], 0.0);
      ASSERT_EQ(disp[3 * n + 2], 0.0);
      ASSERT_EQ(vel[3 * n + 2], 0.0);
    }
    EXPECT_EQ(read<std::uint32_t>(file, g + "/rupture_mask", H5T_NATIVE_UINT32, d), st.rupture_mask);
    EXPECT_EQ(read<double>(file, g + "/crack_face_shear_force_N_per_m", H5T_NATIVE_DOUBLE, d), st.shear_force);
    // damage: the placed cracks' cells only, one bit of NB + NA each
    const auto damage = read<double>(file, g + "/damage_fraction", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nc}));
    std::vector<double> expect_damage(nc, 0.0);
    for (const PlacedCrack& c : f.crack)
      if (st.rupture_mask[c.global]) {
        const CellBlockHost& b = *m.blocks()[c.block];
        expect_damage[c.global] = 1.0 / (b.bonds_per_cell() + b.angles_per_cell());
      }
    EXPECT_EQ(damage, expect_damage);
    // bond states: the placed bonds in their classes, every other bond intact
    const auto state = read<std::uint8_t>(file, g + "/bond_state", H5T_NATIVE_UINT8, d);
    std::vector<std::uint8_t> expect_state(state.size(), 0);
    const std::uint8_t classes[4] = {bond_intra_tensile, 0, bond_inter_tensile, bond_inter_shear};
    for (int k : {0, 2, 3}) {
      const PlacedCrack& c = f.crack[k];
      std::size_t first = 0;  // the cell's first bond
      for (int b = 0; b < c.block; ++b) first += m.blocks()[b]->ncell * m.blocks()[b]->bonds_per_cell();
      first += c.cell * m.blocks()[c.block]->bonds_per_cell();
      if (st.rupture_mask[c.global]) expect_state[first + c.bond] = classes[k];
    }
    EXPECT_EQ(state, expect_state);
    // crack classes per cell: the placed cracks' cells in their classes (the angle rupture
    // too, which no bond state shows), every other cell intact
    const auto crack_class = read<std::uint8_t>(file, g + "/cell_crack_class", H5T_NATIVE_UINT8, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nc}));
    std::vector<std::uint8_t> expect_class(nc, cell_intact);
    for (int k = 0; k < 4; ++k)
      if (st.rupture_mask[f.crack[k].global]) expect_class[f.crack[k].global] = std::uint8_t(1 + k);
    EXPECT_EQ(crack_class, expect_class);
    if (s + 1 == f.states.size()) {
      EXPECT_EQ(crack_class[f.crack[1].global], cell_intra_shear);
    }
    EXPECT_TRUE(chunked_and_deflated(file, g + "/positions_m"));
    EXPECT_TRUE(chunked_and_deflated(file, g + "/bond_state"));
  }
  H5Fclose(file);
}

TEST(Snapshots, XdmfIsRewrittenAfterEveryWrite) {
  const SnapshotFixture& f = fixture();
  TempDir dir("snapshots_xdmf");
  SnapshotWriter w(dir / "snapshots.h5", dir / "snapshots.xdmf", f.model());
  EXPECT_EQ(xdmf_times(dir / "snapshots.xdmf"), 0u);  // valid before the first write
  for (std::size_t s = 0; s < f.states.size(); ++s) {
    w.write(f.states[s], f.metas[s]);
    EXPECT_EQ(xdmf_times(dir / "snapshots.xdmf"), s + 1);
    // the HDF5 file is closed between writes: another program can open it
    const hid_t file = H5Fopen((dir / "snapshots.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(file, 0);
    H5Fclose(file);
  }
  EXPECT_FALSE(fs::exists(dir / "snapshots.xdmf.tmp"));
}

TEST(Snapshots, WriteWaitsForAReaderToLetGo) {
  const SnapshotFixture& f = fixture();
  TempDir dir("snapshots_lock");
  SnapshotWriter w(dir / "snapshots.h5", dir / "snapshots.xdmf", f.model());
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // a reader holding the file (and HDF5's lock on it) for 0.6 s
    const hid_t file = H5Fopen((dir / "snapshots.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const char c = file >= 0 ? 'y' : 'n';
    if (::write(ready[1], &c, 1) != 1) ::_exit(2);
    ::usleep(600000);
    H5Fclose(file);
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  const auto t0 = std::chrono::steady_clock::now();
  w.write(f.states[0], f.metas[0]);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_EQ(w.count(), 1u);
  EXPECT_GT(waited, 0.3);  // it waited for the lock rather than failing
}

TEST(Snapshots, ResumeDropsLaterSnapshots) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  TempDir dir("snapshots_resume");
  const std::string h5 = dir / "snapshots.h5", xdmf = dir / "snapshots.xdmf";
  StateSnapshot st = f.states[1];
  {
    SnapshotWriter w(h5, xdmf, m);
    for (long long step : {0, 100, 200, 300}) {
      st.step = step;
      st.time = 1e-7 * step;
      w.write(st, SnapshotMeta{"interval", 0.001, 1e6});
    }
  }
  EXPECT_EQ(snapshot_groups(h5).size(), 4u);
  {
    SnapshotWriter w(h5, xdmf, m, 150);  // a restart from the checkpoint of step 150
    EXPECT_EQ(w.count(), 2u);
    EXPECT_EQ(snapshot_groups(h5), (std::vector<std::string>{"000000", "000001"}));
    EXPECT_EQ(xdmf_times(xdmf), 2u);
    st.step = 200;
    w.write(st, SnapshotMeta{"peak", 0.002, 2e6});
    EXPECT_EQ(w.count(), 3u);
    EXPECT_EQ(xdmf_times(xdmf), 3u);
  }
  EXPECT_EQ(snapshot_groups(h5), (std::vector<std::string>{"000000", "000001", "000002"}));
  const SnapshotReader r(h5);
  ASSERT_EQ(r.entries().size(), 3u);
  EXPECT_EQ(r.entries()[2].step, 200);
  EXPECT_EQ(r.entries()[2].meta.event, "peak");
  // resuming after the last step keeps all; a fresh writer starts afresh
  { SnapshotWriter w(h5, xdmf, m, 1000); EXPECT_EQ(w.count(), 3u); }
  { SnapshotWriter w(h5, xdmf, m); EXPECT_EQ(w.count(), 0u); }
  EXPECT_TRUE(snapshot_groups(h5).empty());
}

TEST(Snapshots, AHalfWrittenSnapshotIsSkippedAndDroppedOnResume) {
  const SnapshotFixture& f = fixture();
  TempDir dir("snapshots_partial");
  const std::string h5 = dir / "snapshots.h5", xdmf = dir / "snapshots.xdmf";
  {
    SnapshotWriter w(h5, xdmf, f.model());
    write_all(f, w);
  }
  {  // a write killed before its attributes: a group with a dataset only
    const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gcreate2(file, "/snapshots/000003", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = 4;
    const hid_t sp = H5Screate_simple(1, &n, nullptr);
    const hid_t ds = H5Dcreate2(g, "positions_m", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(ds);
    H5Sclose(sp);
    H5Gclose(g);
    H5Fclose(file);
  }
  EXPECT_EQ(SnapshotReader(h5).entries().size(), f.states.size());
  {
    SnapshotWriter w(h5, xdmf, f.model(), f.states.back().step);
    EXPECT_EQ(w.count(), f.states.size());
  }
  EXPECT_EQ(snapshot_groups(h5), (std::vector<std::string>{"000000", "000001", "000002"}));
}

TEST(Snapshots, ResumeRefusesAnotherMesh) {
  const SnapshotFixture& f = fixture();
  TempDir dir("snapshots_other");
  { SnapshotWriter w(dir / "s.h5", dir / "s.xdmf", f.model()); }
  const Mesh other = mesh_rectangle(0.01, 0.01, 2e-3, CellShape::triangle);
  const HostModel m2 = build_model(other, {Material{}}, std::vector<std::uint8_t>(other.num_cells(), 0));
  EXPECT_THROW(SnapshotWriter(dir / "s.h5", dir / "s.xdmf", m2, 10), std::runtime_error);
}

TEST(Snapshots, SnapshotOfAnotherSizeIsRefused) {
  const SnapshotFixture& f = fixture();
  TempDir dir("snapshots_size");
  SnapshotWriter w(dir / "s.h5", dir / "s.xdmf", f.model());
  StateSnapshot st = f.states[0];
  st.rupture_mask.pop_back();
  EXPECT_THROW(w.write(st, f.metas[0]), std::invalid_argument);
  st = f.states[0];
  st.shear_force.clear();  // allowed: written as zeros
  w.write(st, f.metas[0]);
  EXPECT_EQ(w.count(), 1u);
}

TEST(Snapshots, ReaderGivesBackModelAndStates) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  TempDir dir("snapshots_reader");
  {
    SnapshotWriter w(dir / "snapshots.h5", dir / "snapshots.xdmf", m);
    write_all(f, w);
  }
  const SnapshotReader r(dir / "snapshots.h5");
  const HostModel& rm = r.model();
  EXPECT_EQ(rm.x, m.x);
  EXPECT_EQ(rm.y, m.y);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(rm.blocks()[k]->N, m.blocks()[k]->N);
    EXPECT_EQ(rm.blocks()[k]->nodes, m.blocks()[k]->nodes);
    EXPECT_EQ(rm.blocks()[k]->iface, m.blocks()[k]->iface);
  }
  EXPECT_EQ(rm.node_grain, m.node_grain);
  EXPECT_EQ(rm.grain_mineral, m.grain_mineral);
  EXPECT_EQ(rm.mass, m.mass);  // the fragments' centres of mass and speeds, as the run has them
  ASSERT_EQ(rm.materials.size(), 3u);
  EXPECT_EQ(rm.materials[2].name, "biotite");
  EXPECT_EQ(cell_minerals(rm), cell_minerals(m));
  ASSERT_EQ(r.entries().size(), f.states.size());
  for (std::size_t s = 0; s < f.states.size(); ++s) {
    const StateSnapshot st = r.state(s);
    EXPECT_EQ(st.step, f.states[s].step);
    EXPECT_EQ(st.x, f.states[s].x);
    EXPECT_EQ(st.vy, f.states[s].vy);
    EXPECT_EQ(st.rupture_mask, f.states[s].rupture_mask);
    EXPECT_EQ(st.shear_force, f.states[s].shear_force);
    EXPECT_EQ(r.entries()[s].meta.event, f.metas[s].event);
    EXPECT_DOUBLE_EQ(r.entries()[s].meta.stress, f.metas[s].stress);
  }
}

TEST(Snapshots, BondStatesFollowTheMaskBits) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  std::vector<std::uint32_t> broken(m.num_cells(), 0u);
  const PlacedCrack& c = f.crack[3];  // an interface bond of a quad_if cell
  broken[c.global] = 1u << c.bond;
  std::size_t first = 0;
  for (int b = 0; b < c.block; ++b) first += m.blocks()[b]->ncell * m.blocks()[b]->bonds_per_cell();
  first += c.cell * 6;
  EXPECT_EQ(bond_states(m, broken)[first + c.bond], bond_inter_tensile);
  broken[c.global] |= 1u << (rupture_mask::shear_bit0 + c.bond);
  EXPECT_EQ(bond_states(m, broken)[first + c.bond], bond_inter_shear);
  // all bonds and angles of a quad: damage 1
  broken[c.global] = (1u << 18) - 1u;
  EXPECT_EQ(cell_damage(m, broken)[c.global], 1.0);
  EXPECT_THROW(bond_states(m, std::vector<std::uint32_t>(3, 0u)), std::invalid_argument);
}

TEST(Snapshots, XdmfTimesAreDistinct) {
  std::vector<SnapshotEntry> e(5);
  const double t[5] = {0.0, 1e-3, 1e-3, 1e-3, 2e-3};  // the release and its first frame: one state
  for (int i = 0; i < 5; ++i) e[i].time = t[i];
  const std::vector<double> x = xdmf_times(e);
  ASSERT_EQ(x.size(), 5u);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(x[1], 1e-3);
  EXPECT_EQ(x[2], x[1] + xdmf_time_offset_s);
  EXPECT_EQ(x[3], x[2] + xdmf_time_offset_s);
  EXPECT_EQ(x[4], 2e-3);
  EXPECT_EQ(snapshot_event_code("interval"), 0);
  EXPECT_EQ(snapshot_event_names()[snapshot_event_code("release")], "release");
  EXPECT_EQ(snapshot_event_names()[snapshot_event_code("no such event")], "other");
}

// The XDMF as ParaView needs it: each block its own temporal collection of unnamed steps, one
// grid of the block's name in each (so the name is the same at every step), 3-component
// vectors and geometry, per-snapshot numbers as Grid attributes, legends of the codes; the
// reference twin on the reference positions.
TEST(Snapshots, XdmfShapedForParaView) {
  const SnapshotFixture& f = fixture();
  TempDir dir("snapshots_paraview");
  {
    SnapshotWriter w(dir / "snapshots.h5", dir / "snapshots.xdmf", f.model());
    write_all(f, w);
    StateSnapshot again = f.states.back();  // a second snapshot of the last state's step
    w.write(again, SnapshotMeta{"interval", f.metas.back().strain, f.metas.back().stress});
  }
  const std::size_t n = f.states.size() + 1, nn = f.model().num_nodes();
  const std::string x = text_of(dir / "snapshots.xdmf"), r = text_of(dir / "snapshots_reference.xdmf");
  for (const std::string* t : {&x, &r}) {
    EXPECT_EQ(count_of(*t, "<Grid Name=\"cells\" GridType=\"Collection\" CollectionType=\"Temporal\">"), 1u);
    EXPECT_EQ(count_of(*t, "<Grid Name=\"bonds\" GridType=\"Collection\" CollectionType=\"Temporal\">"), 1u);
    EXPECT_EQ(count_of(*t, "<Grid GridType=\"Collection\" CollectionType=\"Spatial\">"), 2 * n);  // unnamed
    EXPECT_EQ(count_of(*t, "<Grid Name=\"cells\" GridType=\"Uniform\">"), n);
    EXPECT_EQ(count_of(*t, "<Grid Name=\"bonds\" GridType=\"Uniform\">"), n);
    EXPECT_EQ(count_of(*t, "<Geometry GeometryType=\"XYZ\">"), 2 * n);
    EXPECT_EQ(count_of(*t, "Dimensions=\"" + std::to_string(nn) + " 3\""), 2 * n * 3);  // geometry, 2 vectors
    EXPECT_EQ(count_of(*t, "Dimensions=\"" + std::to_string(nn) + " 2\""), 0u);
    for (const char* field : {"time_s", "step_index", "axial_strain", "axial_stress_MPa", "event_code"})
      EXPECT_EQ(count_of(*t, std::string("<Attribute Name=\"") + field + "\" AttributeType=\"Scalar\" Center=\"Grid\">"),
                2 * n)
          << field;
    EXPECT_EQ(count_of(*t, "<Attribute Name=\"crack_class\""), n);
    EXPECT_NE(t->find("<Information Name=\"legend:mineral_index\" Value=\"0=quartz;1=feldspar;2=biotite\"/>"),
              std::string::npos);
    EXPECT_NE(t->find("Name=\"legend:crack_class\" Value=\"0=intact;1=intra-granular tensile;2=intra-granular "
                      "shear;3=inter-granular tensile;4=inter-granular shear\""),
              std::string::npos);
    EXPECT_NE(t->find("Name=\"legend:bond_state_class\""), std::string::npos);
    EXPECT_NE(t->find("Name=\"legend:event_code\" Value=\"0=interval;"), std::string::npos);
  }
  EXPECT_EQ(count_of(x, ":/snapshots/000000/positions_m</DataItem>"), 2u);
  EXPECT_EQ(count_of(x, ":/mesh/reference_positions_m</DataItem>"), 0u);
  EXPECT_EQ(count_of(r, ":/mesh/reference_positions_m</DataItem>"), 2 * n);
  EXPECT_EQ(count_of(r, "/positions_m</DataItem>"), 0u);  // no current positions
  // the last two snapshots are of one step: listed 1 ns apart
  std::ostringstream last, after;
  last.precision(17), after.precision(17);
  last << "<Time Value=\"" << f.states.back().time << "\"/>";
  after << "<Time Value=\"" << f.states.back().time + xdmf_time_offset_s << "\"/>";
  EXPECT_EQ(count_of(x, last.str()), 2u);
  EXPECT_EQ(count_of(x, after.str()), 2u);
}

// A file of format_version 1 (two-component points and vectors): read, but not continued.
TEST(Snapshots, TwoComponentFilesAreReadNotResumed) {
  const SnapshotFixture& f = fixture();
  const HostModel& m = f.model();
  TempDir dir("snapshots_v1");
  const std::string h5 = dir / "snapshots.h5", xdmf = dir / "snapshots.xdmf";
  {
    SnapshotWriter w(h5, xdmf, m);
    write_all(f, w);
  }
  {
    const SnapshotReader r3(h5);
    H5Writer w(h5, H5Mode::append);
    const auto two = [&](const std::string& name) {
      std::vector<hsize_t> d;
      const std::vector<double> v = H5Reader(h5).dataset<double>(name.c_str(), &d);
      std::vector<double> xy;
      for (std::size_t i = 0; i < d[0]; ++i) xy.insert(xy.end(), {v[3 * i], v[3 * i + 1]});
      H5Ldelete(w.file(), name.c_str(), H5P_DEFAULT);
      w.dataset(name.c_str(), xy, 2, "m");
    };
    two("/mesh/reference_positions_m");
    H5Ldelete(w.file(), "/mesh/node_mass_kg_per_m", H5P_DEFAULT);  // written since format 2
    for (const SnapshotEntry& e : r3.entries())
      for (const char* ds : {"/positions_m", "/displacement_m", "/velocity_m_s"}) two(e.group + ds);
    H5Adelete(w.file(), "format_version");
    w.integer_attribute(w.file(), "format_version", 1);
  }
  const SnapshotReader r(h5);
  EXPECT_EQ(r.model().x, m.x);
  EXPECT_EQ(r.model().y, m.y);
  // no masses in the file: the lumped areas weigh the nodes, over all nodes the specimen's area
  ASSERT_EQ(r.model().mass.size(), m.num_nodes());
  double area = 0;
  for (double a : r.model().mass) area += a;
  EXPECT_NEAR(area, f.cs.thickness * f.cs.height, 1e-15);
  EXPECT_GT(*std::min_element(r.model().mass.begin(), r.model().mass.end()), 0.0);
  ASSERT_EQ(r.entries().size(), f.states.size());
  for (std::size_t s = 0; s < f.states.size(); ++s) {
    EXPECT_EQ(r.state(s).y, f.states[s].y);
    EXPECT_EQ(r.state(s).vx, f.states[s].vx);
  }
  try {
    SnapshotWriter w(h5, xdmf, m, f.states.back().step);
    FAIL() << "a version 1 file was continued";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("format version 1"), std::string::npos) << e.what();
  }
}
