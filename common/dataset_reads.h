#pragma once
/// \file dataset_reads.h
/// Validating dataset reads shared by the schema modules (stiffness_schema.h, probe_schema.h,
/// fabric_schema.h): a dataset of a required shape whose entries are all finite, or integer indices in a
/// range. A missing dataset, a wrong shape or a bad entry is a one-line gw::InputError naming the file
/// and the dataset; an unreadable file a gw::IoError (from h5::File).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gw::h5 {

class File;

/// An extent of a required shape that any length matches (e.g. the rows of a table).
inline constexpr std::size_t kAnyExtent = static_cast<std::size_t>(-1);

/// "6 x 6", "n x 3" (kAnyExtent as n), "a scalar" for no extents.
std::string shape_text(const std::vector<std::size_t>& dims);

/// Dataset `name` of `shape` (an entry kAnyExtent matches any extent), every entry finite, row-major;
/// `dims` receives the shape found.
std::vector<double> read_finite(const File& f, const std::string& name, const std::vector<std::size_t>& shape,
                                std::vector<std::size_t>* dims = nullptr);

/// Dataset `name` of `n_rows` entries (kAnyExtent: any number), each an integer in [0, bound): checked as a number before it
/// becomes an index (1e300, -1 or 0.5 cannot). `what` names the indexed thing in the message.
std::vector<std::int64_t> read_indices(const File& f, const std::string& name, std::size_t n_rows, std::size_t bound,
                                       const char* what);

/// Attribute `object.name` as 3 finite coordinates [m] (a box corner, a point).
std::array<double, 3> read_point(const File& f, const std::string& object, const char* name);

/// The names of a comma-separated list attribute `object.name`, `n` of them (one per `what`, e.g. "wall").
std::vector<std::string> read_names(const File& f, const std::string& object, const char* name, std::size_t n,
                                    const char* what);
/// `names` joined by commas, as read_names() reads them.
std::string join_names(const std::vector<std::string>& names);

}  // namespace gw::h5
