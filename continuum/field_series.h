#pragma once
/// \file field_series.h
/// The field files of a column run for ParaView (scene key continuum.snapshot_every): beside the output
/// `<stem>.h5`, a directory `<stem>_fields/` with `fields_<index>.pvtu` and its `.vtu` pieces per rank
/// (ElasticWaveSolver::write_fields), and the time series `<stem>.pvd` naming them by relative path, so
/// that the output, the directory and the series can be moved together. No deal.II types.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "continuum/elastic_wave_solver.h"

namespace gw::continuum {

/// The series of field frames of one run.
class FieldSeries {
public:
  /// For the output file `output_path` ("continuum.h5": continuum_fields/, continuum.pvd). Creates the
  /// directory; gw::IoError when it cannot.
  explicit FieldSeries(const std::string& output_path);
  /// Writes the frame of `solver` at the start time of its last step and rewrites the .pvd (rank 0,
  /// atomically) with every frame so far. With the first frame's .pvd in place, the field files of later
  /// frames that an earlier, longer run onto the same output left in the directory are removed (only
  /// the names this class writes: fields_<index>.pvtu, fields_<index>.<rank>.vtu). Collective over
  /// MPI_COMM_WORLD.
  void add(const ElasticWaveSolver& solver);
  /// For a run onto `output_path` that writes no frames, once its output is committed: removes the field
  /// series an earlier run left there, which would pass for this run's: the .pvd when it is one that add()
  /// wrote (a VTK collection naming this output's directory), every frame in the directory (only the names
  /// add() writes) and the directory itself when that leaves it empty. gw::IoError naming a file that
  /// cannot be removed. Not collective: one rank calls it.
  static void remove_earlier(const std::string& output_path);
  const std::string& pvd_path() const { return pvd_; }
  const std::string& directory() const { return dir_; }
  std::size_t size() const { return frames_.size(); }

private:
  void write_pvd() const;  // the .pvd naming frames_ (file names XML-escaped), atomically

  std::string dir_, pvd_, dir_name_;                   // dir_name_: dir_ relative to the .pvd
  std::vector<std::pair<double, std::string>> frames_;  // time [s], .pvtu relative to the .pvd
};

}  // namespace gw::continuum
