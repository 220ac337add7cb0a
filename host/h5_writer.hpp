// Writing HDF5 files with the C API: typed datasets (chunked and compressed when large) with a
// "unit" attribute, groups, string datasets and attributes, no creation times (the same data
// gives the same bytes). Every failure throws naming the file and the object.
#pragma once
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gbdvib {

template <class T>
hid_t h5type();
template <>
inline hid_t h5type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
inline hid_t h5type<int>() { return H5T_NATIVE_INT; }
template <>
inline hid_t h5type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <>
inline hid_t h5type<std::uint32_t>() { return H5T_NATIVE_UINT32; }

// Writes one HDF5 file; every failure throws naming the file and the object.
class H5Writer {
 public:
  explicit H5Writer(const std::string& path) : path_(path) {
    // Strong close: closing the file closes whatever an exception left open.
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (file_ < 0) throw std::runtime_error(path + ": cannot create the HDF5 file");
    deflate_ = H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 && H5Zfilter_avail(H5Z_FILTER_SHUFFLE) > 0;
  }
  ~H5Writer() { close(); }
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  hid_t file() const { return file_; }

  void close() {
    if (file_ >= 0) H5Fclose(file_);
    file_ = -1;
  }

  void group(const char* name) {
    const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
    H5Pset_obj_track_times(gcpl, false);
    const hid_t g = H5Gcreate2(file_, name, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5Pclose(gcpl);
    check(g, name);
    H5Gclose(g);
  }

  // A rows × cols dataset (cols 0: one-dimensional) with its "unit" attribute.
  template <class T>
  void dataset(const char* name, const T* data, std::size_t rows, std::size_t cols, const char* unit) {
    const int rank = cols ? 2 : 1;
    const hsize_t dims[2] = {hsize_t(rows), hsize_t(cols ? cols : 1)};
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl, false);  // the same microstructure gives the same bytes
    const std::size_t n = rows * (cols ? cols : 1);
    if (deflate_ && n >= 4096) {
      const hsize_t per_row = cols ? cols : 1;
      const hsize_t chunk[2] = {std::min<hsize_t>(rows, std::max<hsize_t>(1, 65536 / per_row)), per_row};
      H5Pset_chunk(dcpl, rank, chunk);
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, 4);
    }
    const hid_t ds = H5Dcreate2(file_, name, h5type<T>(), space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    check(ds, name);
    if (n && H5Dwrite(ds, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      H5Dclose(ds);
      check(-1, name);
    }
    string_attribute(ds, "unit", unit);
    H5Dclose(ds);
  }
  template <class T>
  void dataset(const char* name, const std::vector<T>& v, std::size_t cols, const char* unit) {
    const std::size_t per_row = cols ? cols : 1;
    if (v.size() % per_row) throw std::logic_error(path_ + ": " + name + ": ragged rows");
    dataset(name, v.data(), v.size() / per_row, cols, unit);
  }

  // A one-dimensional dataset of fixed-length, null-terminated strings.
  void strings(const char* name, const std::vector<std::string>& v, const char* unit) {
    std::size_t len = 1;
    for (const auto& s : v) len = std::max(len, s.size() + 1);
    std::vector<char> buf(v.size() * len, '\0');
    for (std::size_t i = 0; i < v.size(); ++i) std::copy(v[i].begin(), v[i].end(), buf.begin() + i * len);
    const hid_t str = H5Tcopy(H5T_C_S1);
    H5Tset_size(str, len);
    const hsize_t dims[1] = {hsize_t(v.size())};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl, false);
    const hid_t ds = H5Dcreate2(file_, name, str, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Pclose(dcpl);
    H5Sclose(space);
    if (ds < 0) H5Tclose(str);
    check(ds, name);
    const herr_t w = v.empty() ? 0 : H5Dwrite(ds, str, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    H5Tclose(str);
    if (w < 0) {
      H5Dclose(ds);
      check(-1, name);
    }
    string_attribute(ds, "unit", unit);
    H5Dclose(ds);
  }

  void string_attribute(hid_t loc, const char* name, const std::string& value) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t str = H5Tcopy(H5T_C_S1);
    H5Tset_size(str, value.size() + 1);
    const hid_t a = H5Acreate2(loc, name, str, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t w = a >= 0 ? H5Awrite(a, str, value.c_str()) : -1;
    if (a >= 0) H5Aclose(a);
    H5Tclose(str);
    H5Sclose(space);
    check(w, name);
  }
  void number_attribute(hid_t loc, const char* name, double value) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t w = a >= 0 ? H5Awrite(a, H5T_NATIVE_DOUBLE, &value) : -1;
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    check(w, name);
  }

 private:
  void check(long long id, const char* what) const {
    if (id < 0) throw std::runtime_error(path_ + ": HDF5: cannot write " + what);
  }
  std::string path_;
  hid_t file_ = -1;
  bool deflate_ = false;
};


}  // namespace gbdvib
