#pragma once
/// \file h5_header_check.h
/// Checks of an object's attribute messages and of a group's local heap in the raw bytes of a version-1
/// object header, before libhdf5 decodes them.
///
/// Why: libhdf5 1.10 decodes every attribute message of an object on any attribute lookup (H5Aexists,
/// H5Aopen), and copies the attribute's name (strdup) and data (memcpy of the dataspace's element count
/// times the datatype's size) without checking them against the message's size. A corrupt file can so
/// make it read far past the header's buffer (a segfault under AddressSanitizer in the fuzz corpus,
/// tests/fuzz/crashes/continuum_h5/crash-3338…, and possibly anywhere for a large claimed size).
/// Version-1 object headers (HDF5 File Format Specification, "Version 1 Object Header") carry no
/// checksum, so nothing else stops such bytes; version-2 headers are checksummed and libhdf5 refuses a
/// corrupt one before decoding it, so they are not parsed here. Attributes in dense storage (a
/// fractal heap) are not checked either; grainwave's own files keep them compact.
#include <cstdint>
#include <string>

namespace gw::h5 {

/// Throws gw::InputError(path, object, ...) when the version-1 object header at `header_addr` of the
/// open file `file` (an hid_t opened through the checked read driver), or a continuation chunk of it,
/// holds a message that overruns its chunk or an attribute message whose name (NUL-terminated),
/// datatype, dataspace and data do not fit in the message, or whose datatype is shared or of a class other
/// than integer, float and fixed-length string. Does nothing for other header versions or for
/// files not opened through the checked driver.
void check_attribute_messages(long long file, const std::string& path, const std::string& object,
                              std::uint64_t header_addr);

/// Throws gw::InputError(path, group, ...) when the group whose version-1 object header is at
/// `header_addr` keeps its links in a symbol table whose local heap has a free list that loops or leaves
/// the heap (libhdf5 follows such a list without bound and allocates a node per step). For the root group
/// "/" the copy of its heap address cached in a version 0 or 1 superblock is checked too. Does nothing for
/// other header versions or for files not opened through the checked driver.
void check_group_heap(long long file, const std::string& path, const std::string& group, std::uint64_t header_addr);

}  // namespace gw::h5
