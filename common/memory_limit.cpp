#include "common/memory_limit.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/errors.h"

namespace gw {

double machine_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string name;
    double kib = 0;
    if (s >> name >> kib && name == "MemTotal:" && kib > 0) return kib * 1024.0;  // the file counts in kB
  }
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

void check_memory(const std::string& file, const std::string& key, double estimate, double limit,
                  const std::string& what) {
  if (!(estimate > limit)) return;
  char msg[400];
  std::snprintf(msg, sizeof msg, "needs about %.3g GB of memory (%s), more than the %.3g GB allowed (%s); reduce it",
                estimate / 1e9, what.c_str(), limit / 1e9,
                limit == machine_memory_bytes() ? "the machine's memory, /proc/meminfo MemTotal" : "the caller's limit");
  throw InputError(file, key, msg);
}

double available_disk_bytes(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  struct statvfs fs {};
  if (statvfs(dir.c_str(), &fs) != 0) return std::numeric_limits<double>::infinity();
  return double(fs.f_bavail) * double(fs.f_frsize);
}

void check_disk(const std::string& file, const std::string& key, double estimate, double available,
                const std::string& path, const std::string& what) {
  if (!(estimate > available)) return;
  char msg[600];
  std::snprintf(msg, sizeof msg, "needs about %.3g GB of disk for %s (%s), more than the %.3g GB free where it goes; "
                "reduce it", estimate / 1e9, path.c_str(), what.c_str(), available / 1e9);
  throw InputError(file, key, msg);
}

}  // namespace gw
