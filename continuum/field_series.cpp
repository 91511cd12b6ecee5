/// \file field_series.cpp
/// See field_series.h.
#include "continuum/field_series.h"

#include <mpi.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/temp_output.h"
#include "common/xml_text.h"

namespace gw::continuum {
namespace {

/// The frame index of a field file's name as add() and write_field_frame() name them,
/// "fields_<index>.pvtu" or "fields_<index>.<rank>.vtu", else -1.
long long frame_index(const std::string& name) {
  const std::string prefix = "fields_";
  auto digits = [&](std::size_t from, std::size_t to) {
    return to > from && std::all_of(name.begin() + static_cast<std::ptrdiff_t>(from), name.begin() + static_cast<std::ptrdiff_t>(to),
                                    [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
  };
  if (name.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::size_t dot = name.find('.', prefix.size());
  if (dot == std::string::npos || !digits(prefix.size(), dot) || dot - prefix.size() > 18) return -1;
  const std::string rest = name.substr(dot);
  const bool pvtu = rest == ".pvtu";
  const bool vtu = rest.size() > 5 && rest.compare(rest.size() - 4, 4, ".vtu") == 0 && digits(dot + 1, name.size() - 4);
  return pvtu || vtu ? std::stoll(name.substr(prefix.size(), dot - prefix.size())) : -1;
}

/// Removes the field files in `dir` of frames from `first` on (an earlier, longer run's), only names that
/// frame_index() recognises; gw::IoError naming a file that cannot be removed.
void remove_frames_from(const std::string& dir, std::size_t first) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const long long k = frame_index(it->path().filename().string());
    if (k < 0 || static_cast<unsigned long long>(k) < first) continue;
    std::error_code rm;
    if (!fs::remove(it->path(), rm) && rm)
      throw IoError("cannot remove " + it->path().string() + ", a field file of an earlier run: " + rm.message());
  }
}

/// The output's name without its .h5 extension: "continuum.h5" -> "continuum".
std::string stem_of(const std::string& output_path) {
  const bool h5 = output_path.size() > 3 && output_path.compare(output_path.size() - 3, 3, ".h5") == 0;
  return h5 ? output_path.substr(0, output_path.size() - 3) : output_path;
}

}  // namespace

FieldSeries::FieldSeries(const std::string& output_path) {
  const std::string stem = stem_of(output_path);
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
  const bool first = frames_.size() == 1;
  if (MpiSession::rank() == 0) write_pvd();
  // Once the first frame's series replaces an earlier run's, that run's later frames go (rank 0), before
  // any rank writes this run's next frame under one of their names.
  if (first && MpiSession::rank() == 0) remove_frames_from(dir_, 1);
  if (first) MPI_Barrier(MPI_COMM_WORLD);
}

void FieldSeries::write_pvd() const {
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

void FieldSeries::remove_earlier(const std::string& output_path) {
  const std::string stem = stem_of(output_path), dir = stem + "_fields", pvd = stem + ".pvd";
  const std::string dir_name = dir.substr(dir.find_last_of('/') + 1);
  std::ifstream in(pvd);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  in.close();
  // Only a series written by add(): a VTK collection whose first frame is in this output's directory.
  if (head.find("<VTKFile type=\"Collection\"") != std::string::npos &&
      head.find("file=\"" + xml_escaped(dir_name + "/fields_")) != std::string::npos && std::remove(pvd.c_str()) != 0)
    throw IoError("cannot remove " + pvd + ", the field series of an earlier run onto " + output_path + ": " +
                  std::strerror(errno));
  remove_frames_from(dir, 0);
  ::rmdir(dir.c_str());  // only when that left it empty (rmdir refuses a directory with files in it)
}

}  // namespace gw::continuum
