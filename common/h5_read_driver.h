#pragma once
/// \file h5_read_driver.h
/// The HDF5 file driver every read of grainwave goes through: read-only, from a file on disk or from an
/// in-memory image, and checking each address the library asks for against the file's own size.
///
/// Why our own driver: libhdf5 1.10's metadata accumulator (used by the sec2, stdio and core drivers)
/// copies from its buffer at an address taken from the file without checking it. A corrupt file whose
/// object header points at the undefined address (2⁶⁴ − 1) makes the address check in H5FD_read wrap
/// round and the accumulator copy from a wild pointer (a segfault in H5F__accum_read, also in h5dump).
/// This driver declares no accumulation or sieving, so every read reaches it, and it refuses a read
/// that starts or ends outside the file: the library then reports an error instead of crashing.
#include <cstddef>
#include <cstdint>

namespace gw::h5 {

/// A new file-access property list (hid_t) selecting the checked read driver. With `image` non-null the
/// file is the `size` bytes there (copied when the file is opened); otherwise the path given to H5Fopen
/// is opened read-only. The caller closes the list with H5Pclose.
long long checked_read_fapl(const void* image = nullptr, std::size_t size = 0);

/// The unsigned integer of `n` ≤ 8 bytes at `p`, little-endian as HDF5 encodes its file structures.
std::uint64_t little_endian(const unsigned char* p, std::size_t n);

/// Copies `n` bytes at the HDF5 address `addr` (relative to the file's base address) of the open file
/// `file` (an hid_t) into `out`; false when they are not all inside the file, or when `file` was not
/// opened through the checked driver.
bool read_raw(long long file, std::uint64_t addr, std::size_t n, void* out);

}  // namespace gw::h5
