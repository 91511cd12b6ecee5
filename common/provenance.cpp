#include "common/provenance.h"

#include <cstdio>
#include <ctime>

#include "common/h5_file.h"

namespace gw {

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV offset basis (Fowler–Noll–Vo, 64-bit)
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const char* git_describe() { return GW_GIT_DESCRIBE; }
const char* version_string() { return GW_VERSION; }

void write_provenance(h5::File& file, const std::string& tool, const std::string& scene_file,
                      const std::string& scene_text, const std::string& overrides) {
  file.set_attr("/", "tool", tool);
  file.set_attr("/", "version", version_string());
  file.set_attr("/", "git_describe", git_describe());
  file.set_attr("/", "scene_file", scene_file);
  file.set_attr("/", "scene_text", scene_text);
  file.set_attr("/", "overrides", overrides);
  file.set_attr("/", "input_hash_fnv1a64", fnv1a64_hex(scene_text));
  std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  file.set_attr("/", "created_utc", buf);
  file.set_attr("/", "schema", "grainwave-1");
}

}  // namespace gw
