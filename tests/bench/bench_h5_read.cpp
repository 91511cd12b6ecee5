/// \file bench_h5_read.cpp
/// What the checked read driver (common/h5_read_driver.h) costs against HDF5's default sec2 driver:
/// every dataset of a file read into memory, the two drivers alternated `repeats` times in one process;
/// prints the median wall time of each and their ratio. Usage: bench_h5_read FILE.h5 [repeats]
#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/h5_read_driver.h"

namespace {

struct Totals {
  std::size_t datasets = 0, bytes = 0;
};

herr_t read_one(hid_t loc, const char* name, const H5O_info_t* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  auto* t = static_cast<Totals*>(data);
  const hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
  const hid_t type = H5Dget_type(d);
  const hid_t space = H5Dget_space(d);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  const std::size_t size = H5Tget_size(type);
  std::vector<unsigned char> buffer(n * size);
  if (n > 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0) std::abort();
  t->datasets += 1, t->bytes += buffer.size();
  H5Sclose(space), H5Tclose(type), H5Dclose(d);
  return 0;
}

/// Seconds to open `path` with `fapl` and read all its datasets.
double read_all(const char* path, hid_t fapl, Totals& t) {
  const auto t0 = std::chrono::steady_clock::now();
  const hid_t f = H5Fopen(path, H5F_ACC_RDONLY, fapl);
  if (f < 0) std::abort();
  t = {};
  H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, read_one, &t);
  H5Fclose(f);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_h5_read FILE.h5 [repeats]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 7;
  const hid_t checked = static_cast<hid_t>(gw::h5::checked_read_fapl());
  std::vector<double> sec2, ours;
  Totals t;
  for (int r = 0; r < repeats; ++r) {
    sec2.push_back(read_all(argv[1], H5P_DEFAULT, t));
    ours.push_back(read_all(argv[1], checked, t));
  }
  H5Pclose(checked);
  std::printf("%s: %zu datasets, %.1f MB; median of %d alternated reads: sec2 %.4f s, checked %.4f s, ratio %.3f\n",
              argv[1], t.datasets, t.bytes / 1e6, repeats, median(sec2), median(ours), median(ours) / median(sec2));
  return 0;
}
