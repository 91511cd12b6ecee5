#pragma once
/// \file h5_unwritten.h
/// For tests of hostile input: a dataset whose shape claims many elements that the file never stores
/// (written with the HDF5 C API, as h5::File writes only what it holds).
#include <string>

#include <hdf5.h>

namespace gw::test {

/// Replaces (or creates) the 1-D double dataset `name` of the HDF5 file `path` by an unwritten one of
/// `n` elements; returns false when HDF5 refuses.
inline bool write_unwritten_dataset(const std::string& path, const std::string& name, hsize_t n) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return false;
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) H5Ldelete(file, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t ds = H5Dcreate2(file, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  return H5Fclose(file) >= 0 && ds >= 0;
}

}  // namespace gw::test
