// Writing HDF5 files with the C API: typed datasets (chunked and compressed when large) with a
// "unit" attribute, groups, string datasets and attributes, no creation times (the same data
// gives the same bytes); and reading them back (H5Reader). Every failure throws naming the
// file and the object.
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
template <>
inline hid_t h5type<long long>() { return H5T_NATIVE_LLONG; }

// create: a new file (an existing one is truncated); append: an existing file, read-write.
enum class H5Mode { create, append };

// Writes one HDF5 file; every failure throws naming the file and the object.
class H5Writer {
 public:
  explicit H5Writer(const std::string& path, H5Mode mode = H5Mode::create) : path_(path) {
    // Strong close: closing the file closes whatever an exception left open.
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    file_ = mode == H5Mode::create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl)
                                   : H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl);
    H5Pclose(fapl);
    if (file_ < 0)
      throw std::runtime_error(path + (mode == H5Mode::create ? ": cannot create the HDF5 file"
                                                              : ": cannot open the HDF5 file for writing"));
    deflate_ = H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 && H5Zfilter_avail(H5Z_FILTER_SHUFFLE) > 0;
  }
  ~H5Writer() { close(); }
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  hid_t file() const { return file_; }
  // Datasets of at least n values are chunked and compressed (shuffle + deflate); 4096 unless set.
  void compress_from(std::size_t n) { compress_from_ = std::max<std::size_t>(1, n); }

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
    if (deflate_ && n >= compress_from_) {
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
  void number_attribute(hid_t loc, const char* name, double value) { scalar_attribute(loc, name, value); }
  void integer_attribute(hid_t loc, const char* name, long long value) { scalar_attribute(loc, name, value); }

 private:
  template <class T>
  void scalar_attribute(hid_t loc, const char* name, T value) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(loc, name, h5type<T>(), space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t w = a >= 0 ? H5Awrite(a, h5type<T>(), &value) : -1;
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    check(w, name);
  }
  void check(long long id, const char* what) const {
    if (id < 0) throw std::runtime_error(path_ + ": HDF5: cannot write " + what);
  }
  std::string path_;
  hid_t file_ = -1;
  bool deflate_ = false;
  std::size_t compress_from_ = 4096;
};

// Reads an HDF5 file written by H5Writer: datasets with their shape, string datasets and
// scalar attributes. Every failure throws naming the file and the object.
class H5Reader {
 public:
  // `what` names the file in the message when it cannot be opened ("path: cannot open the <what>").
  explicit H5Reader(const std::string& path, const char* what = "HDF5 file") : path_(path) {
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
    H5Pclose(fapl);
    if (file_ < 0) throw std::runtime_error(path + ": cannot open the " + what);
  }
  ~H5Reader() {
    if (file_ >= 0) H5Fclose(file_);
  }
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  hid_t file() const { return file_; }
  const std::string& path() const { return path_; }
  bool exists(const char* name) const { return H5Lexists(file_, name, H5P_DEFAULT) > 0; }

  // A dataset converted to T, row-major; its dimensions in *dims when asked.
  template <class T>
  std::vector<T> dataset(const char* name, std::vector<hsize_t>* dims = nullptr) const {
    const hid_t ds = H5Dopen2(file_, name, H5P_DEFAULT);
    check(ds, name);
    const hid_t space = H5Dget_space(ds);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> d(std::max(rank, 0));
    if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
    H5Sclose(space);
    std::size_t n = 1;
    for (hsize_t k : d) n *= std::size_t(k);
    std::vector<T> v(n);
    const herr_t r = n ? H5Dread(ds, h5type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) : 0;
    H5Dclose(ds);
    check(r, name);
    if (dims) *dims = d;
    return v;
  }

  // A dataset that a file of this kind must hold: a missing one means the file is not one
  // ("<path>: not a <kind> (no dataset <name>)").
  template <class T>
  std::vector<T> required(const char* name, const char* kind) const {
    if (!exists(name)) throw std::runtime_error(path_ + ": not a " + kind + " (no dataset " + name + ")");
    return dataset<T>(name);
  }

  // A one-dimensional dataset of fixed-length strings (H5Writer::strings).
  std::vector<std::string> strings(const char* name) const {
    const hid_t ds = H5Dopen2(file_, name, H5P_DEFAULT);
    check(ds, name);
    const hid_t type = H5Dget_type(ds), space = H5Dget_space(ds);
    const std::size_t len = H5Tget_size(type);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    std::vector<char> buf(std::size_t(n) * len + 1, '\0');
    const herr_t r = n ? H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) : 0;
    H5Sclose(space);
    H5Tclose(type);
    H5Dclose(ds);
    check(r, name);
    std::vector<std::string> v;
    for (hsize_t i = 0; i < n; ++i) {
      const char* s = buf.data() + i * len;
      v.emplace_back(s, std::find(s, s + len, '\0'));
    }
    return v;
  }

  bool has_attribute(hid_t loc, const char* name) const { return H5Aexists(loc, name) > 0; }
  std::string string_attribute(hid_t loc, const char* name) const {
    const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    check(a, name);
    const hid_t type = H5Aget_type(a);
    const bool is_string = H5Tget_class(type) == H5T_STRING;
    std::vector<char> buf(H5Tget_size(type) + 1, '\0');
    const herr_t r = is_string ? H5Aread(a, type, buf.data()) : -1;
    H5Tclose(type);
    H5Aclose(a);
    check(r, name);
    return std::string(buf.data());
  }
  double number_attribute(hid_t loc, const char* name) const { return scalar_attribute<double>(loc, name); }
  long long integer_attribute(hid_t loc, const char* name) const { return scalar_attribute<long long>(loc, name); }

 private:
  template <class T>
  T scalar_attribute(hid_t loc, const char* name) const {
    const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    check(a, name);
    T v{};
    const herr_t r = H5Aread(a, h5type<T>(), &v);
    H5Aclose(a);
    check(r, name);
    return v;
  }
  void check(long long id, const char* what) const {
    if (id < 0) throw std::runtime_error(path_ + ": HDF5: cannot read " + what);
  }
  std::string path_;
  hid_t file_ = -1;
};


}  // namespace gbdvib
