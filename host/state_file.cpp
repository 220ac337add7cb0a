#include "state_file.hpp"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>

namespace gbdvib {
namespace {

template <class T>
hid_t h5type();
template <>
hid_t h5type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t h5type<int>() { return H5T_NATIVE_INT; }
template <>
hid_t h5type<std::uint32_t>() { return H5T_NATIVE_UINT32; }

template <class T>
void write_ds(hid_t file, const char* name, const std::vector<T>& v, const char* unit) {
  const hsize_t dims[1] = {hsize_t(v.size())};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  // No creation times in the object headers: the same state gives the same file bytes.
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, false);
  const hid_t ds = H5Dcreate2(file, name, h5type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  if (ds < 0) throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
  if (!v.empty()) H5Dwrite(ds, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  const hid_t aspace = H5Screate(H5S_SCALAR);
  const hid_t str = H5Tcopy(H5T_C_S1);
  H5Tset_size(str, std::string(unit).size() + 1);
  const hid_t attr = H5Acreate2(ds, "unit", str, aspace, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, str, unit);
  H5Aclose(attr);
  H5Tclose(str);
  H5Sclose(aspace);
  H5Dclose(ds);
  H5Sclose(space);
}

template <class T>
std::vector<T> read_ds(hid_t file, const char* name) {
  const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(std::string("HDF5: no dataset ") + name);
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<T> v(n);
  if (n) H5Dread(ds, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(ds);
  return v;
}

}  // namespace

void write_state(const std::string& path, const HostModel& model, const StateSnapshot& s) {
  const std::string tmp = path + ".tmp";
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(path + ": cannot create the state file");
  write_ds(f, "step", std::vector<double>{double(s.step)}, "1");
  write_ds(f, "time", std::vector<double>{s.time}, "s");
  write_ds(f, "x0", model.x, "m");
  write_ds(f, "y0", model.y, "m");
  write_ds(f, "x", s.x, "m");
  write_ds(f, "y", s.y, "m");
  write_ds(f, "vx", s.vx, "m/s");
  write_ds(f, "vy", s.vy, "m/s");
  std::vector<int> nodes, shape;
  for (const CellBlockHost* b : model.blocks())
    for (std::size_t c = 0; c < b->ncell; ++c) {
      shape.push_back(b->N);
      for (int a = 0; a < 4; ++a) nodes.push_back(a < b->N ? b->nodes[c * b->N + a] : -1);
    }
  write_ds(f, "cell_nodes", nodes, "node ids, 4 per cell (-1 pads a triangle)");
  write_ds(f, "cell_shape", shape, "nodes per cell");
  write_ds(f, "broken", s.broken, "bit mask per cell: bonds, then angles, then shear-failed interface bonds from bit 26");
  write_ds(f, "shear_force", s.shear_force, "N/m");
  H5Fflush(f, H5F_SCOPE_GLOBAL);
  H5Fclose(f);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot move the state file into place");
}

StateSnapshot read_state(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(path + ": cannot open the state file");
  StateSnapshot s;
  s.step = (long long)read_ds<double>(f, "step").at(0);
  s.time = read_ds<double>(f, "time").at(0);
  s.x = read_ds<double>(f, "x");
  s.y = read_ds<double>(f, "y");
  s.vx = read_ds<double>(f, "vx");
  s.vy = read_ds<double>(f, "vy");
  s.broken = read_ds<std::uint32_t>(f, "broken");
  s.shear_force = read_ds<double>(f, "shear_force");
  H5Fclose(f);
  return s;
}

}  // namespace gbdvib
