/// \file field_series.cpp
/// See field_series.h.
#include "continuum/field_series.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "common/errors.h"
#include "common/temp_output.h"
#include "common/xml_text.h"

namespace gw::continuum {

FieldSeries::FieldSeries(const std::string& output_path) {
  const bool h5 = output_path.size() > 3 && output_path.compare(output_path.size() - 3, 3, ".h5") == 0;
  const std::string stem = h5 ? output_path.substr(0, output_path.size() - 3) : output_path;
  dir_ = stem + "_fields";
  pvd_ = stem + ".pvd";
  dir_name_ = dir_.substr(dir_.find_last_of('/') + 1);
  if (::mkdir(dir_.c_str(), 0777) != 0 && errno != EEXIST)
    throw IoError("cannot create the field directory " + dir_ + ": " + std::strerror(errno));
}

void FieldSeries::add(const ElasticWaveSolver& solver) {
  char name[32];
  std::snprintf(name, sizeof name, "fields_%06zu", frames_.size());
  solver.write_fields(dir_ + "/" + name);
  frames_.emplace_back(solver.time() - solver.dt(), dir_name_ + "/" + name + ".pvtu");
  if (MpiSession::rank() != 0) return;
  TempOutput tmp(pvd_);
  {
    std::ofstream f(tmp.path());
    f.precision(17);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    for (const auto& [t, file] : frames_)
      f << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << xml_escaped(file) << "\"/>\n";
    f << "  </Collection>\n</VTKFile>\n";
    f.close();
    if (!f) throw IoError("cannot write the field series " + pvd_);
  }
  tmp.commit();
}

}  // namespace gw::continuum
