/// \file dataset_reads.cpp
/// See dataset_reads.h.
#include "common/dataset_reads.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "common/h5_file.h"

namespace gw::h5 {

std::string shape_text(const std::vector<std::size_t>& dims) {
  std::string s;
  for (std::size_t k = 0; k < dims.size(); ++k)
    s += (k ? " x " : "") + (dims[k] == kAnyExtent ? std::string("n") : std::to_string(dims[k]));
  return dims.empty() ? "a scalar" : s;
}

std::vector<double> read_finite(const File& f, const std::string& name, const std::vector<std::size_t>& shape,
                                std::vector<std::size_t>* dims) {
  if (!f.exists(name)) throw InputError(f.path(), name, "dataset missing");
  std::vector<std::size_t> got;
  std::vector<double> v = f.read_double(name, &got);
  bool ok = got.size() == shape.size();
  for (std::size_t k = 0; ok && k < shape.size(); ++k) ok = shape[k] == kAnyExtent || shape[k] == got[k];
  if (!ok) throw InputError(f.path(), name, "expected " + shape_text(shape) + ", found " + shape_text(got));
  const auto bad = std::find_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
  if (bad != v.end())
    throw InputError(f.path(), name, "entry " + std::to_string(bad - v.begin()) + " is not finite (allowed: finite numbers)");
  if (dims) *dims = got;
  return v;
}

std::vector<std::int64_t> read_indices(const File& f, const std::string& name, std::size_t n_rows, std::size_t bound,
                                       const char* what) {
  const std::vector<double> v = read_finite(f, name, {n_rows});
  std::vector<std::int64_t> out(v.size());
  for (std::size_t r = 0; r < v.size(); ++r) {
    const double x = v[r];
    if (!(x >= 0 && x < static_cast<double>(bound) && x == std::floor(x))) {
      std::ostringstream msg;
      msg << "row " << r << ": " << what << " index " << x << " not an integer in 0.." << static_cast<double>(bound) - 1;
      throw InputError(f.path(), name, msg.str());
    }
    out[r] = static_cast<std::int64_t>(x);
  }
  return out;
}

std::array<double, 3> read_point(const File& f, const std::string& object, const char* name) {
  const std::vector<double> v = f.get_attr_doubles(object, name);
  if (v.size() != 3 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    throw InputError(f.path(), object + "." + name, "expected 3 finite coordinates [m], found " + std::to_string(v.size()) +
                                                        " entries" + (v.size() == 3 ? " not all finite" : ""));
  return {{v[0], v[1], v[2]}};
}

std::vector<std::string> read_names(const File& f, const std::string& object, const char* name, std::size_t n,
                                    const char* what) {
  const std::string key = object + "." + name;
  if (!f.has_attr(object, name)) throw InputError(f.path(), key, std::string("missing attribute (one name per ") + what + ")");
  const std::string joined = f.get_attr_string(object, name);
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= joined.size(); ++k)
    if (k == joined.size() || joined[k] == ',') {
      out.push_back(joined.substr(start, k - start));
      start = k + 1;
    }
  if (out.size() != n)
    throw InputError(f.path(), key, std::to_string(out.size()) + " names for " + std::to_string(n) + " " + what +
                                        "s (allowed: one name per " + what + ")");
  return out;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k ? "," : "") + names[k];
  return out;
}

}  // namespace gw::h5
