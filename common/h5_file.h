#pragma once
/// \file h5_file.h
/// A small RAII wrapper over the HDF5 C API: with its read driver (h5_read_driver.h), the only place that
/// includes hdf5.h.
/// Datasets are row-major double/int64/uint8 arrays with a `units` attribute; groups are created
/// on demand from slash-separated paths ("probes/walls/sigma_n").
#include <cstdint>
#include <string>
#include <vector>

namespace gw::h5 {

/// An HDF5 file opened for writing (truncating) or reading. Errors throw gw::IoError naming the file.
class File {
public:
  enum class Mode { kCreate, kRead, kAppend };
  File(const std::string& path, Mode mode);
  /// Opens an in-memory file image (the bytes of an .h5 file) read-only, touching no disk; `name` stands
  /// in for the file name in messages. The bytes are copied: `image` need not outlive the File.
  File(const std::string& name, const void* image, std::size_t size);
  /// Closes the file if close() was not called, ignoring any failure: call close() to learn of one.
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  const std::string& path() const { return path_; }

  /// Flushes and closes the file; throws gw::IoError naming it when the data could not all be written
  /// (disk full, file-size limit). A file written for output must be closed this way before it is used.
  void close();

  /// Writes a dataset of shape `dims` (row-major, product of dims == data.size()).
  void write(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& dims,
             const std::string& units);
  void write(const std::string& name, const std::vector<std::int64_t>& data,
             const std::vector<std::size_t>& dims, const std::string& units = "1");
  void write(const std::string& name, const std::vector<std::uint8_t>& data,
             const std::vector<std::size_t>& dims, const std::string& units = "1");
  /// A 1-D double dataset.
  void write(const std::string& name, const std::vector<double>& data, const std::string& units) {
    write(name, data, {data.size()}, units);
  }

  /// String / numeric attributes on a group or dataset ("/" is the root).
  void set_attr(const std::string& object, const std::string& name, const std::string& value);
  void set_attr(const std::string& object, const std::string& name, double value);
  void set_attr(const std::string& object, const std::string& name, const std::vector<double>& value);

  bool exists(const std::string& name) const;
  /// Reads a dataset as doubles (converting integer types); `dims` receives its shape.
  std::vector<double> read_double(const std::string& name, std::vector<std::size_t>* dims = nullptr) const;
  std::vector<std::int64_t> read_int(const std::string& name, std::vector<std::size_t>* dims = nullptr) const;
  /// True when `object` exists and carries attribute `name`.
  bool has_attr(const std::string& object, const std::string& name) const;
  std::string get_attr_string(const std::string& object, const std::string& name) const;
  /// The string attribute, or `fallback` when `object` or the attribute does not exist.
  std::string get_attr_string_or(const std::string& object, const std::string& name, const std::string& fallback) const {
    return has_attr(object, name) ? get_attr_string(object, name) : fallback;
  }
  double get_attr_double(const std::string& object, const std::string& name) const;
  std::vector<double> get_attr_doubles(const std::string& object, const std::string& name) const;

private:
  void ensure_parent_groups(const std::string& name);  // creates every group above `name`
  std::string path_;
  long long id_ = -1;  // hid_t, kept opaque so hdf5.h stays out of this header
};

}  // namespace gw::h5
