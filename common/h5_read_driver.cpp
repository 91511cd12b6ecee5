#include "common/h5_read_driver.h"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

namespace gw::h5 {
namespace {

/// What H5Pset_driver stores in the property list (copied by value): the image, if any.
struct Config {
  const void* image;
  std::size_t size;
};

/// One open file. HDF5's public part must come first: the library casts between the two.
struct ReadFile {
  H5FD_t pub;
  int fd = -1;                       // the file on disk, or -1 for an image
  std::vector<unsigned char> bytes;  // the image's copy
  haddr_t eof = 0;                   // the file's size in bytes
  haddr_t eoa = 0;                   // the end of the address space HDF5 has declared
  dev_t device = 0;
  ino_t inode = 0;
};

/// The largest address this driver hands out: what off_t can hold (the sec2 driver's limit, HDF5's
/// H5FDsec2.c), so no offset below overflows.
constexpr haddr_t kMaxAddr = (haddr_t{1} << (8 * sizeof(off_t) - 1)) - 1;

herr_t push_error(H5E_minor_t what, const char* message) {
  H5Epush2(H5E_DEFAULT, __FILE__, "checked_read", __LINE__, H5E_ERR_CLS, H5E_VFL, what, "%s", message);
  return -1;
}

ReadFile* cast(H5FD_t* f) { return reinterpret_cast<ReadFile*>(f); }
const ReadFile* cast(const H5FD_t* f) { return reinterpret_cast<const ReadFile*>(f); }

void* fapl_copy(const void* config) { return new (std::nothrow) Config(*static_cast<const Config*>(config)); }
herr_t fapl_free(void* config) {
  delete static_cast<Config*>(config);
  return 0;
}

/// Copies `n` bytes at `addr` of the file into `out`; false when they are not all inside it.
bool read_bytes(const ReadFile& file, haddr_t addr, std::size_t n, unsigned char* out) {
  if (addr > file.eof || n > file.eof - addr) return false;
  if (file.fd < 0) return std::memcpy(out, file.bytes.data() + addr, n), true;
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(file.fd, out + done, n - done, static_cast<off_t>(addr + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    done += static_cast<std::size_t>(got);
  }
  return true;
}

/// False when a version 0 or 1 superblock at the start of the file (HDF5 File Format Specification,
/// "Superblock": 8-byte offsets) points at a driver information block that does not fit in the file.
/// libhdf5 1.10 allocates the block's claimed size (a 32-bit field) before it reads it: a corrupt file
/// claiming 1.7 GB made one H5Fopen take seconds (tests/fuzz/crashes/continuum_h5/timeout-5c3b…).
/// Any other layout is left to the library's own checks.
bool driver_block_fits(const ReadFile& file) {
  static const unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  unsigned char sb[64];
  if (!read_bytes(file, 0, sizeof sb, sb) || std::memcmp(sb, kSignature, 8) != 0) return true;
  const int version = sb[8], offset_size = sb[13];
  if (version > 1 || offset_size != 8) return true;
  const unsigned char* addresses = sb + (version == 0 ? 24 : 28);  // base, free space, end of file, driver
  const std::uint64_t base = little_endian(addresses, 8), driver = little_endian(addresses + 24, 8);
  if (driver == ~std::uint64_t{0}) return true;  // the undefined address: no driver information block
  const std::uint64_t at = base + driver;         // relative to the base address
  unsigned char header[16];                       // version, 3 reserved, size (4), driver id (8)
  if (at < base || !read_bytes(file, at, sizeof header, header)) return false;
  return little_endian(header + 4, 4) <= file.eof - at - sizeof header;
}

H5FD_t* open_file(const char* name, unsigned flags, hid_t fapl, haddr_t maxaddr) {
  if (flags & (H5F_ACC_RDWR | H5F_ACC_TRUNC | H5F_ACC_CREAT)) {
    push_error(H5E_CANTOPENFILE, "the checked read driver opens files read-only");
    return nullptr;
  }
  if (maxaddr == 0 || maxaddr == HADDR_UNDEF || maxaddr > kMaxAddr) maxaddr = kMaxAddr;
  const auto* config = static_cast<const Config*>(H5Pget_driver_info(fapl));
  auto* file = new (std::nothrow) ReadFile();
  if (!file) return nullptr;
  if (config && config->image) {
    const auto* p = static_cast<const unsigned char*>(config->image);
    try {
      file->bytes.assign(p, p + config->size);
    } catch (const std::bad_alloc&) {
      delete file;
      push_error(H5E_CANTALLOC, "cannot copy the file image");
      return nullptr;
    }
    file->eof = config->size;
  } else {
    file->fd = ::open(name, O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (file->fd < 0 || ::fstat(file->fd, &st) != 0) {
      if (file->fd >= 0) ::close(file->fd);
      delete file;
      push_error(H5E_CANTOPENFILE, "cannot open the file for reading");
      return nullptr;
    }
    file->eof = static_cast<haddr_t>(st.st_size);
    file->device = st.st_dev;
    file->inode = st.st_ino;
  }
  const char* refused = file->eof > maxaddr ? "the file is larger than the driver's address space"
                        : !driver_block_fits(*file) ? "the superblock's driver information block lies outside the file"
                                                    : nullptr;
  if (refused) {
    if (file->fd >= 0) ::close(file->fd);
    delete file;
    push_error(H5E_OVERFLOW, refused);
    return nullptr;
  }
  return &file->pub;
}

herr_t close_file(H5FD_t* f) {
  ReadFile* file = cast(f);
  const int rc = file->fd >= 0 ? ::close(file->fd) : 0;
  delete file;
  return rc == 0 ? 0 : push_error(H5E_CANTCLOSEFILE, "cannot close the file");
}

/// HDF5 compares drivers' files to find one file opened twice: the same inode, or the same image copy.
int compare(const H5FD_t* a, const H5FD_t* b) {
  const ReadFile* x = cast(a);
  const ReadFile* y = cast(b);
  if (x->fd < 0 || y->fd < 0) return x < y ? -1 : (x > y ? 1 : 0);
  if (x->device != y->device) return x->device < y->device ? -1 : 1;
  if (x->inode != y->inode) return x->inode < y->inode ? -1 : 1;
  return 0;
}

herr_t query(const H5FD_t*, unsigned long* flags) {
  // No H5FD_FEAT_ACCUMULATE_METADATA, H5FD_FEAT_DATA_SIEVE or aggregation: every read reaches read().
  if (flags) *flags = 0;
  return 0;
}

haddr_t get_eoa(const H5FD_t* f, H5FD_mem_t) { return cast(f)->eoa; }
herr_t set_eoa(H5FD_t* f, H5FD_mem_t, haddr_t addr) {
  if (addr > kMaxAddr) return push_error(H5E_OVERFLOW, "end of address space beyond the driver's limit");
  cast(f)->eoa = addr;
  return 0;
}
haddr_t get_eof(const H5FD_t* f, H5FD_mem_t) { return cast(f)->eof; }

/// The handle is the driver's own file (read_raw() reads through it).
herr_t get_handle(H5FD_t* f, hid_t, void** handle) {
  if (!handle) return push_error(H5E_BADVALUE, "no handle pointer");
  *handle = cast(f);
  return 0;
}

/// A read of [addr, addr + size): refused unless it lies inside the declared address space (checked
/// without overflow: the library's own check wraps for addresses near 2⁶⁴). Bytes past the end of the
/// file but inside the address space read as zero, as with HDF5's sec2 driver.
herr_t read_at(H5FD_t* f, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buffer) {
  ReadFile* file = cast(f);
  if (addr == HADDR_UNDEF || addr > file->eoa || size > file->eoa - addr)
    return push_error(H5E_OVERFLOW, "read outside the file's address space (corrupt file)");
  auto* out = static_cast<unsigned char*>(buffer);
  const haddr_t available = addr < file->eof ? file->eof - addr : 0;
  const std::size_t from_file = available < size ? static_cast<std::size_t>(available) : size;
  if (from_file > 0 && !read_bytes(*file, addr, from_file, out)) return push_error(H5E_READERROR, "cannot read the file");
  std::memset(out + from_file, 0, size - from_file);
  return 0;
}

herr_t refuse_write(H5FD_t*, H5FD_mem_t, hid_t, haddr_t, size_t, const void*) {
  return push_error(H5E_WRITEERROR, "the checked read driver does not write");
}

herr_t nothing_to_flush(H5FD_t*, hid_t, hbool_t) { return 0; }

H5FD_class_t make_class() {
  H5FD_class_t c{};
  c.name = "gw_checked_read";
  c.maxaddr = kMaxAddr;
  c.fc_degree = H5F_CLOSE_WEAK;
  c.fapl_size = sizeof(Config);
  c.fapl_copy = fapl_copy;
  c.fapl_free = fapl_free;
  c.open = open_file;
  c.close = close_file;
  c.cmp = compare;
  c.query = query;
  c.get_eoa = get_eoa;
  c.set_eoa = set_eoa;
  c.get_eof = get_eof;
  c.get_handle = get_handle;
  c.read = read_at;
  c.write = refuse_write;
  c.flush = nothing_to_flush;
  c.truncate = nothing_to_flush;
  // Every kind of data in one address space, as in HDF5's sec2 driver (H5FD_FLMAP_DICHOTOMY).
  const H5FD_mem_t map[H5FD_MEM_NTYPES] = H5FD_FLMAP_DICHOTOMY;
  for (int i = 0; i < H5FD_MEM_NTYPES; ++i) c.fl_map[i] = map[i];
  return c;
}

hid_t driver_id() {
  static const H5FD_class_t cls = make_class();
  static const hid_t id = H5FDregister(&cls);
  return id;
}

}  // namespace

std::uint64_t little_endian(const unsigned char* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t k = n; k-- > 0;) v = (v << 8) | p[k];
  return v;
}

bool read_raw(long long file, std::uint64_t addr, std::size_t n, void* out) {
  const hid_t fapl = H5Fget_access_plist(static_cast<hid_t>(file));
  const bool ours = fapl >= 0 && H5Pget_driver(fapl) == driver_id();
  void* handle = nullptr;
  const bool got = ours && H5Fget_vfd_handle(static_cast<hid_t>(file), fapl, &handle) >= 0 && handle;
  if (fapl >= 0) H5Pclose(fapl);
  if (!got) return false;
  const ReadFile& f = *static_cast<const ReadFile*>(handle);
  const haddr_t at = addr + f.pub.base_addr;
  return at >= addr && read_bytes(f, at, n, static_cast<unsigned char*>(out));
}

long long checked_read_fapl(const void* image, std::size_t size) {
  const hid_t driver = driver_id();
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  const Config config{image, size};
  if (driver < 0 || fapl < 0 || H5Pset_driver(fapl, driver, &config) < 0) {
    if (fapl >= 0) H5Pclose(fapl);
    return -1;
  }
  return fapl;
}

}  // namespace gw::h5
