#include "common/h5_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "common/errors.h"
#include "common/h5_header_check.h"
#include "common/h5_read_driver.h"

namespace gw::h5 {
namespace {

/// Silences HDF5's own error stack printing (we throw our own messages instead), and keeps the library
/// from closing files at exit: every File closes its own, and HDF5 1.10 crashes when its exit handler
/// meets a file whose close failed (disk full), turning an I/O error into a segmentation fault.
struct QuietErrors {
  QuietErrors() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const QuietErrors quiet_errors;

/// deflate's largest compression ratio (zlib's technical details: 1032:1), rounded up.
constexpr double kMaxCompression = 1100.0;

/// The open files (ids) that HDF5 failed to read (a lookup, an open, a read). libhdf5 1.10's state after
/// such a failure on a corrupt file (a group heap claiming exabytes: the allocation fails) is unreliable,
/// and a later lookup in the same file can segfault inside the library (tests/fuzz/crashes/stiffness_h5/:
/// crash-a408… after two failed lookups, crash-78e0… after a failed open), so such a file is refused from
/// then on. The files of one process are read from one thread.
std::set<long long>& corrupt_files() {
  static std::set<long long> ids;
  return ids;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw IoError("HDF5 file '" + path + "': " + what);
}

/// A read of `file` that HDF5 failed: reported, and the file refused from then on (corrupt_files).
[[noreturn]] void fail_read(hid_t file, const std::string& path, const std::string& what) {
  corrupt_files().insert(file);
  fail(path, what);
}

/// The groups of each open file whose local heap was checked (check_group_heap).
std::map<long long, std::set<std::string>>& checked_groups() {
  static std::map<long long, std::set<std::string>> groups;
  return groups;
}

void forget(long long file) {
  corrupt_files().erase(file);
  checked_groups().erase(file);
}

/// Refuses to read `name` from a file that HDF5 failed to read before, and checks the local heap of each
/// group on the path to `name`, from the root down, before libhdf5 looks a link up in it
/// (h5_header_check.h). Each group is found through its parent, already checked, and checked once.
void check_readable(hid_t file, const std::string& path, const std::string& name) {
  if (corrupt_files().count(file))
    throw InputError(path, name, "not read: HDF5 failed to read this file before (corrupt file?)");
  auto& checked = checked_groups()[file];
  for (std::size_t end = 0; end != std::string::npos; end = name.find('/', end + 1)) {
    const std::string group = end == 0 ? "/" : name.substr(0, end);
    if (group.empty() || checked.count(group)) continue;
    H5O_info_t info;
    // A group that cannot be found is not checked here: the read that follows reports it.
    if (H5Oget_info_by_name2(file, group.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return;
    try {
      check_group_heap(file, path, group, info.addr);
    } catch (...) {
      corrupt_files().insert(file);
      throw;
    }
    checked.insert(group);
  }
}

template <class T>
hid_t native_type();
template <>
hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

void write_string_attr(hid_t obj, const std::string& name, const std::string& value, const std::string& path) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t attr = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char empty = '\0';
  herr_t st = attr < 0 ? -1 : H5Awrite(attr, type, value.empty() ? &empty : value.data());
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  if (st < 0) fail(path, "cannot write attribute '" + name + "'");
}

template <class T>
void write_impl(hid_t file, const std::string& path, const std::string& name, const std::vector<T>& data,
                const std::vector<std::size_t>& dims, const std::string& units) {
  std::size_t n = 1;
  std::vector<hsize_t> hd(dims.begin(), dims.end());
  for (auto d : dims) n *= d;
  if (n != data.size()) fail(path, "dataset '" + name + "': shape does not match data size");
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(file, name.c_str(), H5P_DEFAULT);
  hid_t space = H5Screate_simple(static_cast<int>(hd.size()), hd.data(), nullptr);
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t ds = H5Dcreate2(file, name.c_str(), native_type<T>(), space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (ds < 0) {
    H5Sclose(space);
    fail(path, "cannot create dataset '" + name + "'");
  }
  herr_t st = n ? H5Dwrite(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) : 0;
  try {
    write_string_attr(ds, "units", units, path);
  } catch (...) {
    H5Dclose(ds);
    H5Sclose(space);
    throw;
  }
  const herr_t closed = H5Dclose(ds);  // flushes the dataset's buffered data: a failed write may show here
  H5Sclose(space);
  if (st < 0 || closed < 0) fail(path, "cannot write dataset '" + name + "'");
}

/// True for the number types grainwave files hold: IEEE binary32/binary64 floats and integers of 1, 2, 4
/// or 8 bytes using all their bits, either byte order. libhdf5 1.10 converts any other float or integer
/// layout bit by bit, and a corrupt one (a mantissa or exponent field beyond the type's size) overruns a
/// stack buffer in H5T__bit_get_d (tests/fuzz/crashes/continuum_h5/crash-86b1…).
bool standard_number_type(hid_t type) {
  if (type < 0) return false;
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_FLOAT) {
    for (hid_t ieee : {H5T_IEEE_F32LE, H5T_IEEE_F32BE, H5T_IEEE_F64LE, H5T_IEEE_F64BE})
      if (H5Tequal(type, ieee) > 0) return true;
    return false;
  }
  if (cls != H5T_INTEGER) return false;
  const std::size_t size = H5Tget_size(type);
  const H5T_order_t order = H5Tget_order(type);
  return (size == 1 || size == 2 || size == 4 || size == 8) && H5Tget_precision(type) == 8 * size &&
         H5Tget_offset(type) == 0 && (order == H5T_ORDER_LE || order == H5T_ORDER_BE || size == 1);
}

template <class T>
std::vector<T> read_impl(hid_t file, const std::string& path, const std::string& name,
                         std::vector<std::size_t>* dims) {
  check_readable(file, path, name);
  hid_t ds = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (ds < 0) fail_read(file, path, "missing dataset '" + name + "'");
  // Numbers of at most 8 bytes, as every grainwave file stores them: HDF5 converts any other float or
  // integer width, allocating a conversion buffer of at least one element (a corrupt type can claim
  // hundreds of MB per element).
  const hid_t ftype = H5Dget_type(ds);
  const H5T_class_t cls = ftype < 0 ? H5T_NO_CLASS : H5Tget_class(ftype);
  const std::size_t width = ftype < 0 ? 0 : H5Tget_size(ftype);
  const bool standard = standard_number_type(ftype);
  if (ftype >= 0) H5Tclose(ftype);
  if (!standard) {
    H5Dclose(ds);
    throw InputError(path, name, "expected IEEE floats or whole-byte integers of at most 8 bytes, found a type of class " +
                                     std::to_string(static_cast<int>(cls)) + " and " + std::to_string(width) + " bytes");
  }
  hid_t space = H5Dget_space(ds);
  int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> hd(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, hd.data(), nullptr);
  std::size_t n = 1;
  bool overflow = false;
  for (auto d : hd) {
    overflow |= d != 0 && n > std::numeric_limits<std::size_t>::max() / sizeof(T) / d;
    n *= d;
  }
  // The shape is only a claim of the file: before allocating, it must fit the bytes the file stores for
  // the dataset (times the best ratio HDF5's deflate filter reaches, for compressed datasets).
  const double claimed = static_cast<double>(n) * static_cast<double>(sizeof(T));
  // A corrupt layout can claim a storage size beyond the file itself (tests/fuzz/crashes/continuum_h5/
  // crash-4051…: 35 TB claimed in a 23 KB file), so the stored bytes count up to the file's size only.
  hsize_t file_size = 0;
  if (H5Fget_filesize(file, &file_size) < 0) file_size = 0;
  const double stored = std::min(static_cast<double>(H5Dget_storage_size(ds)), static_cast<double>(file_size));
  if (overflow || claimed > kMaxCompression * stored + 64.0) {
    H5Sclose(space);
    H5Dclose(ds);
    char what[200];
    std::snprintf(what, sizeof what, "the shape claims %.4g elements (%.4g bytes) but the file stores %.4g bytes for it",
                  overflow ? std::numeric_limits<double>::infinity() : static_cast<double>(n), claimed, stored);
    throw InputError(path, name, what);
  }
  // Unfiltered storage (compact: in the object header; contiguous: one block) holds exactly the shape's
  // elements at the file type's width. libhdf5 1.10 does not check a compact dataset's size against
  // its shape and copies from a null buffer when they differ (tests/fuzz/crashes/continuum_h5/crash-9fd0…:
  // 2 doubles stored in 0 bytes).
  const hid_t dcpl = H5Dget_create_plist(ds);
  const H5D_layout_t layout = dcpl < 0 ? H5D_LAYOUT_ERROR : H5Pget_layout(dcpl);
  const int n_filters = dcpl < 0 ? -1 : H5Pget_nfilters(dcpl);
  if (dcpl >= 0) H5Pclose(dcpl);
  const double needed = static_cast<double>(n) * static_cast<double>(width);
  const double held = static_cast<double>(H5Dget_storage_size(ds));
  const bool plain = layout == H5D_COMPACT || layout == H5D_CONTIGUOUS;
  if (layout == H5D_LAYOUT_ERROR || n_filters < 0 || (plain && n > 0 && held != needed)) {
    H5Sclose(space);
    H5Dclose(ds);
    corrupt_files().insert(file);  // refused from now on, as after any failed read
    char what[200];
    std::snprintf(what, sizeof what, "its storage (%.4g bytes) does not hold the %.4g elements of its shape (%.4g bytes)",
                  held, static_cast<double>(n), needed);
    throw InputError(path, name, what);
  }
  std::vector<T> out(n);
  herr_t st = n ? H5Dread(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  H5Sclose(space);
  H5Dclose(ds);
  if (st < 0) fail_read(file, path, "cannot read dataset '" + name + "'");
  if (dims) dims->assign(hd.begin(), hd.end());
  return out;
}

hid_t open_object(hid_t file, const std::string& path, const std::string& object) {
  check_readable(file, path, object);
  hid_t obj = H5Oopen(file, object.c_str(), H5P_DEFAULT);
  if (obj < 0) fail_read(file, path, "missing object '" + object + "'");
  return obj;
}

/// open_object() for reading `object`'s attributes: its attribute messages checked first
/// (h5_header_check.h), since libhdf5 decodes them all on any attribute lookup.
hid_t open_attributes(hid_t file, const std::string& path, const std::string& object) {
  const hid_t obj = open_object(file, path, object);
  H5O_info_t info;
  try {
    if (H5Oget_info2(obj, &info, H5O_INFO_BASIC) < 0) fail_read(file, path, "cannot read the header of '" + object + "'");
    check_attribute_messages(file, path, object, info.addr);
  } catch (...) {
    H5Oclose(obj);
    corrupt_files().insert(file);
    throw;
  }
  return obj;
}

}  // namespace

File::File(const std::string& path, Mode mode) : path_(path) {
  if (mode == Mode::kCreate) {
    // The 1.8 file format at least: an attribute too large for an object header (64 KB, e.g. the
    // scene text of a long list packing) then moves to the object's dense attribute storage instead of
    // failing. HDF5 1.8 and later read such files.
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
  } else if (mode == Mode::kRead) {
    // Reads go through the checked driver (h5_read_driver.h): a corrupt file is an error, not a crash.
    const hid_t fapl = static_cast<hid_t>(checked_read_fapl());
    if (fapl >= 0) id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
    if (fapl >= 0) H5Pclose(fapl);
  } else {
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  }
  if (id_ < 0) fail(path, mode == Mode::kCreate ? "cannot create" : "cannot open (missing or not HDF5)");
}

File::File(const std::string& name, const void* image, std::size_t size) : path_(name) {
  // The checked read driver started from a copy of the image: H5Fopen never opens `name` on disk.
  const hid_t fapl = size > 0 ? static_cast<hid_t>(checked_read_fapl(image, size)) : -1;
  if (fapl >= 0) id_ = H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl);
  if (fapl >= 0) H5Pclose(fapl);
  if (id_ < 0) fail(name, "cannot open (not HDF5)");
}

File::~File() {
  if (id_ < 0) return;
  forget(id_);
  H5Fclose(static_cast<hid_t>(id_));
}

void File::close() {
  if (id_ < 0) return;
  const hid_t id = static_cast<hid_t>(id_);
  forget(id_);
  id_ = -1;
  // H5Fflush first: it reports a failed write of the cached metadata, and a failed H5Fclose alone can
  // leave the library holding the half-written file until exit.
  const herr_t flushed = H5Fflush(id, H5F_SCOPE_LOCAL);
  const herr_t closed = H5Fclose(id);
  if (flushed < 0 || closed < 0) fail(path_, "cannot write the file completely (disk full or file-size limit?)");
}

void File::write(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& dims,
                 const std::string& units) {
  write_impl(id_, path_, name, data, dims, units);
}
void File::write(const std::string& name, const std::vector<std::int64_t>& data,
                 const std::vector<std::size_t>& dims, const std::string& units) {
  write_impl(id_, path_, name, data, dims, units);
}
void File::write(const std::string& name, const std::vector<std::uint8_t>& data,
                 const std::vector<std::size_t>& dims, const std::string& units) {
  write_impl(id_, path_, name, data, dims, units);
}

void File::ensure_parent_groups(const std::string& name) {
  std::size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos) {
    std::string g = name.substr(0, pos);
    if (H5Lexists(id_, g.c_str(), H5P_DEFAULT) <= 0) {
      hid_t gid = H5Gcreate2(id_, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (gid < 0) fail(path_, "cannot create group '" + g + "'");
      H5Gclose(gid);
    }
  }
}

void File::set_attr(const std::string& object, const std::string& name, const std::string& value) {
  if (object != "/" && !exists(object)) {
    ensure_parent_groups(object + "/");
  }
  hid_t obj = open_object(id_, path_, object);
  write_string_attr(obj, name, value, path_);
  H5Oclose(obj);
}

void File::set_attr(const std::string& object, const std::string& name, double value) {
  set_attr(object, name, std::vector<double>{value});
}

void File::set_attr(const std::string& object, const std::string& name, const std::vector<double>& value) {
  if (object != "/" && !exists(object)) ensure_parent_groups(object + "/");
  hid_t obj = open_object(id_, path_, object);
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hsize_t n = value.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t attr = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_DOUBLE, value.data());
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Oclose(obj);
  if (st < 0) fail(path_, "cannot write attribute '" + name + "' on '" + object + "'");
}

bool File::exists(const std::string& name) const {
  if (name == "/") return true;
  check_readable(id_, path_, name);
  // H5Lexists: > 0 present, 0 absent, < 0 the lookup failed (not the same as absent).
  const auto link = [&](const std::string& n) {
    const htri_t e = H5Lexists(id_, n.c_str(), H5P_DEFAULT);
    if (e < 0) {
      corrupt_files().insert(id_);
      throw InputError(path_, name, "HDF5 cannot read the groups on this path (corrupt file?)");
    }
    return e > 0;
  };
  std::size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos)
    if (!link(name.substr(0, pos))) return false;
  return link(name);
}

std::vector<double> File::read_double(const std::string& name, std::vector<std::size_t>* dims) const {
  return read_impl<double>(id_, path_, name, dims);
}

std::vector<std::int64_t> File::read_int(const std::string& name, std::vector<std::size_t>* dims) const {
  return read_impl<std::int64_t>(id_, path_, name, dims);
}

std::string File::get_attr_string(const std::string& object, const std::string& name) const {
  hid_t obj = open_attributes(id_, path_, object);
  hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  if (attr < 0) {
    H5Oclose(obj);
    fail_read(id_, path_, "missing attribute '" + name + "' on '" + object + "'");
  }
  hid_t type = H5Aget_type(attr);
  // One string of the stored size: a file may claim another shape or a size larger than it stores, and
  // H5Aread would then write past the buffer (or the buffer alone would exhaust the memory).
  hid_t space = H5Aget_space(attr);
  const hssize_t n_points = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  const std::size_t size = type < 0 ? 0 : H5Tget_size(type);
  const hsize_t stored = H5Aget_storage_size(attr);
  if (n_points != 1 || size == 0 || H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) != 0 ||
      size > stored) {
    if (type >= 0) H5Tclose(type);
    H5Aclose(attr);
    H5Oclose(obj);
    throw InputError(path_, object + "." + name,
                     "expected one fixed-length string, found " + std::to_string(n_points) + " element(s) of " +
                         std::to_string(size) + " bytes with " + std::to_string(stored) + " bytes stored");
  }
  std::string out(size, '\0');
  hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, out.size());
  herr_t st = H5Aread(attr, mem, out.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(attr);
  H5Oclose(obj);
  if (st < 0) fail_read(id_, path_, "cannot read attribute '" + name + "'");
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

std::vector<double> File::get_attr_doubles(const std::string& object, const std::string& name) const {
  hid_t obj = open_attributes(id_, path_, object);
  hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  if (attr < 0) {
    H5Oclose(obj);
    fail_read(id_, path_, "missing attribute '" + name + "' on '" + object + "'");
  }
  hid_t space = H5Aget_space(attr);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  // Numbers of at most 8 bytes, as many as the attribute stores: a corrupt file can claim a shape of
  // 2⁶⁰ elements for a few stored bytes (tests/fuzz/crashes/stiffness_h5/crash-7a8a…).
  const hid_t type = H5Aget_type(attr);
  const H5T_class_t cls = type < 0 ? H5T_NO_CLASS : H5Tget_class(type);
  const std::size_t width = type < 0 ? 0 : H5Tget_size(type);
  const bool standard = standard_number_type(type);
  if (type >= 0) H5Tclose(type);
  const double stored = static_cast<double>(H5Aget_storage_size(attr));
  if (!standard || n < 0 ||
      static_cast<double>(n) * static_cast<double>(width) != stored) {
    H5Aclose(attr);
    H5Oclose(obj);
    char what[200];
    std::snprintf(what, sizeof what, "expected IEEE floats or whole-byte integers of at most 8 bytes, found %.4g element(s) of class %d and %zu bytes with %.4g bytes stored",
                  static_cast<double>(n), static_cast<int>(cls), width, stored);
    throw InputError(path_, object + "." + name, what);
  }
  std::vector<double> out(static_cast<std::size_t>(n));
  herr_t st = out.empty() ? 0 : H5Aread(attr, H5T_NATIVE_DOUBLE, out.data());
  H5Aclose(attr);
  H5Oclose(obj);
  if (st < 0) fail_read(id_, path_, "cannot read attribute '" + name + "'");
  return out;
}

bool File::has_attr(const std::string& object, const std::string& name) const {
  if (object != "/" && !exists(object)) return false;
  hid_t obj = open_attributes(id_, path_, object);
  const htri_t yes = H5Aexists(obj, name.c_str());
  H5Oclose(obj);
  if (yes < 0) fail_read(id_, path_, "cannot read the attributes of '" + object + "'");
  return yes > 0;
}

double File::get_attr_double(const std::string& object, const std::string& name) const {
  auto v = get_attr_doubles(object, name);
  if (v.empty()) fail(path_, "empty attribute '" + name + "'");
  return v[0];
}

}  // namespace gw::h5
