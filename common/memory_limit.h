#pragma once
/// \file memory_limit.h
/// The memory a run may ask for: the machine's physical memory, and the refusal of an input whose
/// estimated need exceeds a limit (before anything is allocated), naming the key that sets the size.
#include <string>

namespace gw {

/// The machine's physical memory [bytes]: MemTotal of /proc/meminfo, else sysconf's page count × page size.
double machine_memory_bytes();

/// Throws gw::InputError(file, key, ...) when `estimate` [bytes] exceeds `limit` [bytes]; the message gives
/// both (in GB) and `what` (how the estimate was made, e.g. "6e10 spheres × 1600 B").
void check_memory(const std::string& file, const std::string& key, double estimate, double limit,
                  const std::string& what);

}  // namespace gw
