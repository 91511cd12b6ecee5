#include "common/h5_header_check.h"

#include <hdf5.h>

#include <cstring>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "common/h5_read_driver.h"

namespace gw::h5 {
namespace {

// Message types and layouts of the HDF5 File Format Specification (version 1 object headers, the
// attribute, datatype, dataspace and symbol table messages).
constexpr unsigned kAttribute = 0x000C, kContinuation = 0x0010, kSymbolTable = 0x0011;
constexpr std::size_t kMaxChunks = 64;         // continuation chunks followed per header (loops end)
constexpr std::size_t kMaxChunkBytes = 1 << 24;  // larger chunks are not read here (libhdf5 checks them)

struct Sizes {
  std::size_t offsets = 8, lengths = 8;  // sizeof_addr, sizeof_size of the file
};

/// Elements of a dataspace message `ds` of `n` bytes; false when it is malformed or its count overflows.
bool dataspace_elements(const unsigned char* ds, std::size_t n, const Sizes& z, std::uint64_t* count) {
  if (n < 4) return false;
  const unsigned version = ds[0], rank = ds[1];
  std::size_t start = 0;
  if (version == 1) start = 8;
  else if (version == 2) start = 4;
  else return false;
  if (version == 2 && ds[3] == 0) return *count = 1, true;  // scalar
  if (version == 2 && ds[3] == 2) return *count = 0, true;  // null
  if (rank > 32 || start + rank * z.lengths > n) return false;
  std::uint64_t c = 1;
  for (unsigned d = 0; d < rank; ++d) {
    const std::uint64_t dim = little_endian(ds + start + d * z.lengths, z.lengths);
    if (dim != 0 && c > ~std::uint64_t{0} / dim) return false;
    c *= dim;
  }
  return *count = c, true;  // rank 0 in version 1: a scalar, 1 element
}

/// Whether the attribute message `m` of `n` bytes holds its parts (HDF5 spec, "Attribute Message",
/// versions 1–3): name (NUL-terminated), an unshared datatype of a class grainwave writes (integer,
/// float, fixed-length string), an unshared dataspace, then the data of count × element size.
bool attribute_fits(const unsigned char* m, std::size_t n, const Sizes& z) {
  if (n < 8) return false;
  const unsigned version = m[0], flags = version == 1 ? 0u : m[1];
  if (version < 1 || version > 3) return false;
  const std::size_t name = little_endian(m + 2, 2), dt = little_endian(m + 4, 2), ds = little_endian(m + 6, 2);
  const auto pad = [version](std::size_t x) { return version == 1 ? (x + 7) / 8 * 8 : x; };
  std::size_t p = version == 3 ? 9 : 8;
  if (name == 0 || p + name > n || !std::memchr(m + p, 0, name)) return false;
  p += pad(name);
  if (p + dt > n) return false;
  const unsigned char* type = m + p;
  p += pad(dt);
  if (p + ds > n) return false;
  const unsigned char* space = m + p;
  p += pad(ds);
  if (p > n) return false;
  // A shared datatype or dataspace (a reference to another message) is not checked here: refused.
  if (flags & 0x3) return false;
  // Datatype message: class in the low 4 bits of byte 0, element size in bytes 4..7, then the class's
  // properties. Only the classes grainwave's attributes use are accepted, with their full properties:
  // fixed-point (class 0: offset and precision, 4 bytes), floating point (1: 12 bytes), string (3: none).
  // libhdf5's decoding of the other classes reads member names and enumeration values without bounds
  // (a 4-byte read past the header, tests/fuzz/crashes/continuum_h5/crash-aca1…).
  static const std::size_t kProperties[4] = {4, 12, 0, 0};
  const unsigned cls = type[0] & 0x0f;
  if (dt < 8 || (cls != 0 && cls != 1 && cls != 3) || dt < 8 + kProperties[cls]) return false;
  const std::uint64_t element = little_endian(type + 4, 4);
  std::uint64_t count = 0;
  if (!dataspace_elements(space, ds, z, &count)) return false;
  if (count != 0 && element > ~std::uint64_t{0} / count) return false;
  return count * element <= n - p;
}

[[noreturn]] void refuse(const std::string& path, const std::string& object, const std::string& what) {
  throw InputError(path, object, "corrupt object header: " + what);
}

/// The sizes of offsets and lengths of `file`, false when the superblock's are out of range (libhdf5
/// refuses such a file itself).
bool file_sizes(long long file, Sizes* z) {
  const hid_t fcpl = H5Fget_create_plist(static_cast<hid_t>(file));
  std::size_t so = 8, sl = 8;
  if (fcpl < 0 || H5Pget_sizes(fcpl, &so, &sl) < 0) so = sl = 8;
  if (fcpl >= 0) H5Pclose(fcpl);
  if (so < 1 || so > 8 || sl < 1 || sl > 8) return false;
  z->offsets = so, z->lengths = sl;
  return true;
}

/// Calls `visit(type, flags, body, size)` for each message of the version-1 object header at
/// `header_addr` and of its continuation chunks, after checking that the message fits its chunk. Does
/// nothing for other versions or for files not opened through the checked driver.
template <class Visit>
void for_each_v1_message(long long file, const std::string& path, const std::string& object,
                         std::uint64_t header_addr, const Sizes& z, Visit&& visit) {
  unsigned char prefix[16];
  if (!read_raw(file, header_addr, sizeof prefix, prefix) || prefix[0] != 1) return;  // not version 1 (or unreadable: libhdf5 reports it)
  // The prefix (version, reserved, message count, reference count, header size) is padded to 16 bytes;
  // chunk 0 follows it.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunks{{header_addr + 16, little_endian(prefix + 8, 4)}};
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    if (chunks.size() > kMaxChunks) refuse(path, object, "more than 64 continuation chunks");
    const auto [at, size] = chunks[c];
    if (size > kMaxChunkBytes) return;
    std::vector<unsigned char> chunk(size);
    if (!read_raw(file, at, chunk.size(), chunk.data())) refuse(path, object, "a chunk lies outside the file");
    // Messages: type (2), size (2), flags (1), reserved (3), then the data, each 8-byte aligned.
    for (std::size_t p = 0; p + 8 <= chunk.size();) {
      const unsigned type = static_cast<unsigned>(little_endian(&chunk[p], 2));
      const std::size_t n = little_endian(&chunk[p + 2], 2), flags = chunk[p + 4];
      const unsigned char* body = chunk.data() + p + 8;
      if (n > chunk.size() - p - 8) refuse(path, object, "a message overruns its chunk");
      // libhdf5 decodes a continuation's address and length whatever the message's size says (a
      // continuation of size 0 led it into a chunk this check would not have read, crash-aca1…).
      if (type == kContinuation && n < z.offsets + z.lengths) refuse(path, object, "a continuation message too short for its address and length");
      if (type == kContinuation)
        chunks.emplace_back(little_endian(body, z.offsets), little_endian(body + z.offsets, z.lengths));
      visit(type, flags, body, n);
      p += 8 + n;
    }
  }
}

/// Checks the local heap at `heap_addr` (HDF5 File Format Specification, "Local Heaps": signature
/// "HEAP", version 0, data segment size, offset of the free list's head, data segment address; each free
/// block starts with the offset of the next one and its own size). libhdf5 1.10 follows the free list
/// without bounding its length (H5HL__fl_deserialize) and allocates a node per block, so a list that
/// loops back allocates until the memory runs out (tests/fuzz/crashes/continuum_h5/oom-0843…).
/// Free blocks do not overlap and each holds its two fields, so a sound list has at most
/// size / (2 × sizeof_size) blocks.
void check_local_heap(long long file, const std::string& path, const std::string& object, std::uint64_t heap_addr,
                      const Sizes& z) {
  constexpr std::uint64_t kFreeNull = 1;  // the list's terminator (H5HL_FREE_NULL)
  unsigned char h[8 + 8 + 8 + 8];
  const std::size_t header = 8 + 2 * z.lengths + z.offsets;
  if (!read_raw(file, heap_addr, header, h)) refuse(path, object, "its group's local heap lies outside the file");
  if (std::memcmp(h, "HEAP", 4) != 0 || h[4] != 0) return;  // not a local heap: libhdf5 refuses it itself
  const std::uint64_t size = little_endian(h + 8, z.lengths);
  std::uint64_t next = little_endian(h + 8 + z.lengths, z.lengths);
  const std::uint64_t data = little_endian(h + 8 + 2 * z.lengths, z.offsets);
  const std::uint64_t field = 2 * z.lengths;
  // The data segment lies inside the file (libhdf5 reads the prefix and a contiguous segment as one
  // image of prefix + size bytes; a size near 2⁶⁴ made it copy a negative length, crash-885a…).
  unsigned char last = 0;
  if (size > (std::uint64_t{1} << 40) || data + size < data || (size > 0 && !read_raw(file, data + size - 1, 1, &last)))
    refuse(path, object, "its group's local heap claims a data segment outside the file");
  for (std::uint64_t blocks = 0; next != kFreeNull; ++blocks) {
    if (blocks > size / field) refuse(path, object, "its group's local heap has a free list that loops");
    if (next > size || size - next < field) refuse(path, object, "its group's local heap has a free block outside the heap");
    unsigned char b[16];
    if (!read_raw(file, data + next, field, b)) refuse(path, object, "its group's local heap lies outside the file");
    const std::uint64_t offset = next, length = little_endian(b + z.lengths, z.lengths);
    next = little_endian(b, z.lengths);
    if (length < field || length > size - offset) refuse(path, object, "its group's local heap has a free block of a wrong size");
  }
}

}  // namespace

void check_attribute_messages(long long file, const std::string& path, const std::string& object,
                              std::uint64_t header_addr) {
  Sizes z;
  if (!file_sizes(file, &z)) return;
  for_each_v1_message(file, path, object, header_addr, z,
                      [&](unsigned type, std::size_t flags, const unsigned char* body, std::size_t n) {
                        if (type == kAttribute && !(flags & 0x2) && !attribute_fits(body, n, z))
                          refuse(path, object, "an attribute message does not hold its name, type, dataspace and data, or its type is not an integer, float or string");
                      });
}

void check_group_heap(long long file, const std::string& path, const std::string& group, std::uint64_t header_addr) {
  Sizes z;
  if (!file_sizes(file, &z)) return;
  for_each_v1_message(file, path, group, header_addr, z,
                      [&](unsigned type, std::size_t flags, const unsigned char* body, std::size_t n) {
                        // Symbol table message: the group's B-tree address, then its local heap's.
                        if (type == kSymbolTable && !(flags & 0x2) && n >= 2 * z.offsets)
                          check_local_heap(file, path, group, little_endian(body + z.offsets, z.offsets), z);
                      });
  if (group != "/") return;
  // A version 0 or 1 superblock caches the root group's B-tree and heap addresses in its root symbol
  // table entry (HDF5 spec, "Superblock" and "Symbol Table Entry": cache type 1, scratch pad B-tree
  // address then heap address); libhdf5 may use that copy.
  unsigned char sb[128];
  const std::size_t o = z.offsets;
  if (!read_raw(file, 0, 24 + 4 * o + 2 * o + 8 + 2 * o + 4, sb) || std::memcmp(sb, "\x89HDF\r\n\x1a\n", 8) != 0) return;
  const unsigned version = sb[8];
  if (version > 1) return;
  const std::size_t entry = (version == 0 ? 24 : 28) + 4 * o;  // after the four addresses
  if (!read_raw(file, 0, entry + 2 * o + 8 + 2 * o, sb)) return;
  if (little_endian(sb + entry + 2 * o, 4) == 1) check_local_heap(file, path, group, little_endian(sb + entry + 2 * o + 8 + o, o), z);
}

}  // namespace gw::h5
