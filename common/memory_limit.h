#pragma once
/// \file memory_limit.h
/// The memory a run may ask for: the machine's physical memory, and the refusal of an input whose
/// estimated need exceeds a limit (before anything is allocated), naming the key that sets the size; the
/// same for the disk space an output will take.
#include <string>

namespace gw {

/// The machine's physical memory [bytes]: MemTotal of /proc/meminfo, else sysconf's page count × page size.
double machine_memory_bytes();

/// Throws gw::InputError(file, key, ...) when `estimate` [bytes] exceeds `limit` [bytes]; the message gives
/// both (in GB) and `what` (how the estimate was made, e.g. "6e10 spheres × 1600 B").
void check_memory(const std::string& file, const std::string& key, double estimate, double limit,
                  const std::string& what);

/// The bytes an unprivileged writer may still put on the file system that holds the output `path` (in its
/// directory; statvfs f_bavail × f_frsize), +inf when that cannot be told.
double available_disk_bytes(const std::string& path);

/// Throws gw::InputError(file, key, ...) when `estimate` [bytes] to be written to `path` exceeds the space
/// `available` [bytes] there; the message gives both (in GB), `what` and the directory.
void check_disk(const std::string& file, const std::string& key, double estimate, double available,
                const std::string& path, const std::string& what);

}  // namespace gw
