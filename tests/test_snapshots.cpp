// The snapshot file: every dataset and attribute read back with the HDF5 C API against the
// model and the states written, chunked and compressed; the XDMF rewritten after each write;
// a resume drops the later snapshots; the reader gives back what was written.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/snapshots.hpp"
#include "common/cell_layout.hpp"
#include "snapshot_fixture.hpp"
#include "temp_dir.hpp"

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

std::size_t xdmf_times(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  const std::string t = s.str();
  std::size_t n = 0;
  for (std::size_t p = t.find("<Time "); p != std::string::npos; p = t.find("<Time ", p + 1)) ++n;
  EXPECT_NE(t.find("</Xdmf>"), std::string::npos) << path << " is not complete";
  return n;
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
  ASSERT_EQ(d, (std::vector<hsize_t>{m.num_nodes(), 2}));
  for (std::size_t n = 0; n < m.num_nodes(); ++n) {
    ASSERT_EQ(xy[2 * n], m.x[n]);
    ASSERT_EQ(xy[2 * n + 1], m.y[n]);
  }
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
    const auto pos = read<double>(file, g + "/positions_m", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nn, 2}));
    const auto disp = read<double>(file, g + "/displacement_m", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nn, 2}));
    const auto vel = read<double>(file, g + "/velocity_m_s", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nn, 2}));
    for (std::size_t n = 0; n < nn; ++n) {
      ASSERT_EQ(pos[2 * n], st.x[n]);
      ASSERT_EQ(pos[2 * n + 1], st.y[n]);
      ASSERT_EQ(disp[2 * n], st.x[n] - m.x[n]);
      ASSERT_EQ(disp[2 * n + 1], st.y[n] - m.y[n]);
      ASSERT_EQ(vel[2 * n], st.vx[n]);
      ASSERT_EQ(vel[2 * n + 1], st.vy[n]);
    }
    EXPECT_EQ(read<std::uint32_t>(file, g + "/rupture_mask", H5T_NATIVE_UINT32, d), st.broken);
    EXPECT_EQ(read<double>(file, g + "/crack_face_shear_force_N_per_m", H5T_NATIVE_DOUBLE, d), st.shear_force);
    // damage: the placed cracks' cells only, one bit of NB + NA each
    const auto damage = read<double>(file, g + "/damage_fraction", H5T_NATIVE_DOUBLE, d);
    ASSERT_EQ(d, (std::vector<hsize_t>{nc}));
    std::vector<double> expect_damage(nc, 0.0);
    for (const PlacedCrack& c : f.crack)
      if (st.broken[c.global]) {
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
      if (st.broken[c.global]) expect_state[first + c.bond] = classes[k];
    }
    EXPECT_EQ(state, expect_state);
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
  st.broken.pop_back();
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
  ASSERT_EQ(rm.materials.size(), 3u);
  EXPECT_EQ(rm.materials[2].name, "biotite");
  EXPECT_EQ(cell_minerals(rm), cell_minerals(m));
  ASSERT_EQ(r.entries().size(), f.states.size());
  for (std::size_t s = 0; s < f.states.size(); ++s) {
    const StateSnapshot st = r.state(s);
    EXPECT_EQ(st.step, f.states[s].step);
    EXPECT_EQ(st.x, f.states[s].x);
    EXPECT_EQ(st.vy, f.states[s].vy);
    EXPECT_EQ(st.broken, f.states[s].broken);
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
