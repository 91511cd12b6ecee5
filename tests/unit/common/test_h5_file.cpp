// Unit tests of the HDF5 wrapper: round trips of datasets and attributes, clear errors.
#include <catch2/catch.hpp>
#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "common/errors.h"
#include "common/h5_file.h"
#include "common/provenance.h"
#include "tests/h5_unwritten.h"

TEST_CASE("HDF5 datasets and attributes round-trip", "[h5]") {
  const std::string path = "test_h5_roundtrip.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.write("a/b/x", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3}, "m");
    f.write("ids", std::vector<std::int64_t>{7, 8}, {2});
    f.set_attr("/", "tool", "test");
    f.set_attr("a", "dt", 4e-7);
    gw::write_provenance(f, "test", "scene.toml", "x = 1", "");
  }
  gw::h5::File f(path, gw::h5::File::Mode::kRead);
  std::vector<std::size_t> dims;
  CHECK(f.read_double("a/b/x", &dims) == std::vector<double>{1, 2, 3, 4, 5, 6});
  CHECK(dims == std::vector<std::size_t>{2, 3});
  CHECK(f.read_int("ids") == std::vector<std::int64_t>{7, 8});
  CHECK(f.get_attr_string("a/b/x", "units") == "m");
  CHECK(f.get_attr_double("a", "dt") == 4e-7);
  CHECK(f.get_attr_string("/", "input_hash_fnv1a64") == gw::fnv1a64_hex("x = 1"));
  CHECK(f.exists("a/b/x"));
  CHECK_FALSE(f.exists("a/c/x"));
  CHECK_THROWS_AS(f.read_double("nope"), gw::IoError);
  std::remove(path.c_str());
}

TEST_CASE("opening a missing file is an IoError naming it", "[h5]") {
  try {
    gw::h5::File f("/nonexistent/dir/x.h5", gw::h5::File::Mode::kRead);
    FAIL("no error");
  } catch (const gw::IoError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/dir/x.h5") != std::string::npos);
  }
}

TEST_CASE("a dataset whose shape claims more than the file stores is refused before allocating", "[h5]") {
  const std::string path = "test_h5_claimed.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.close();
  }
  REQUIRE(gw::test::write_unwritten_dataset(path, "huge", hsize_t(1) << 40));  // 2^40 doubles, none stored
  gw::h5::File f(path, gw::h5::File::Mode::kRead);
  try {
    f.read_double("huge");
    FAIL("no error");
  } catch (const gw::InputError& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
    CHECK(std::string(e.what()).find("huge") != std::string::npos);
  }
  std::remove(path.c_str());
}

// A scene above 64 KB (the limit of an attribute stored in the object header) must be stored in full:
// a 1500-sphere list scene is ~ 100 KB. The text is compared byte for byte; the file opened from its
// bytes in memory (the fuzzers' path) reads the same.
TEST_CASE("provenance keeps a scene text above 64 KB", "[h5]") {
  std::string scene = "[packing]\ntype = \"list\"\n";
  for (int i = 0; i < 1500; ++i)
    scene += "[[packing.particles]]\nposition = [" + std::to_string(i) + "e-3, 0.0, 0.0]\nradius = 0.5e-3\n";
  REQUIRE(scene.size() > 90000);
  const std::string path = "test_h5_large_scene.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    gw::write_provenance(f, "test", "big.toml", scene, "material.mu=0.1\n");
    f.close();
  }
  const gw::h5::File f(path, gw::h5::File::Mode::kRead);
  CHECK(f.get_attr_string("/", "scene_text") == scene);
  CHECK(f.get_attr_string("/", "overrides") == "material.mu=0.1\n");
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const gw::h5::File image("memory.h5", bytes.data(), bytes.size());
  CHECK(image.get_attr_string("/", "scene_text") == scene);
  std::remove(path.c_str());
}

// A string attribute read into one string must hold one string: a file (hostile or not written by
// grainwave) whose attribute has three 40-byte strings would make H5Aread write 120 bytes into a
// 40-byte buffer. Expect an InputError naming the attribute instead.
TEST_CASE("a string attribute of another shape is refused, not read past its buffer", "[h5]") {
  const std::string path = "test_h5_attr_shape.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.set_attr("/", "tool", "test");
    f.close();
  }
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 40);
    const hsize_t three = 3;
    const hid_t space = H5Screate_simple(1, &three, nullptr);
    const hid_t attr = H5Acreate2(file, "names", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const std::string text(120, 'x');
    REQUIRE(H5Awrite(attr, type, text.data()) >= 0);
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
  }
  const gw::h5::File f(path, gw::h5::File::Mode::kRead);
  CHECK(f.get_attr_string("/", "tool") == "test");
  try {
    f.get_attr_string("/", "names");
    FAIL("no InputError");
  } catch (const gw::InputError& e) {
    CHECK(e.key() == "/.names");
    CHECK(e.file() == path);
  }
  std::remove(path.c_str());
}

// A dataset read as numbers must store numbers of at most 8 bytes: a float type padded to 1 MB per
// element (a corrupt file claimed 364 MB) makes HDF5 allocate a conversion buffer per element and take
// seconds on a file of kilobytes. Expect an InputError naming the dataset.
TEST_CASE("a dataset of numbers wider than 8 bytes is refused", "[h5]") {
  const std::string path = "test_h5_wide_type.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.write("ok", std::vector<double>{1, 2}, "m");
    f.close();
  }
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t wide = H5Tcopy(H5T_IEEE_F64LE);
    REQUIRE(H5Tset_size(wide, 1 << 20) >= 0);  // 64-bit precision in a 1 MB element
    const hsize_t two = 2;
    const hid_t space = H5Screate_simple(1, &two, nullptr);
    const hid_t ds = H5Dcreate2(file, "wide", wide, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::vector<unsigned char> zeros(2u << 20, 0);  // two elements of the wide type, value 0
    REQUIRE(H5Dwrite(ds, wide, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data()) >= 0);
    H5Dclose(ds);
    H5Sclose(space);
    H5Tclose(wide);
    H5Fclose(file);
  }
  const gw::h5::File f(path, gw::h5::File::Mode::kRead);
  CHECK(f.read_double("ok") == std::vector<double>{1, 2});
  try {
    f.read_double("wide");
    FAIL("no InputError");
  } catch (const gw::InputError& e) {
    CHECK(e.key() == "wide");
  }
  std::remove(path.c_str());
}

// Only IEEE binary32/64 floats and integers that use all their bytes are read: libhdf5 converts any
// other layout bit by bit, and a corrupt layout overran a stack buffer inside the library (a fuzzer
// finding). Non-standard but well-formed layouts written here must be refused too, as datasets and as
// attributes, naming the dataset or `object.attribute`.
TEST_CASE("numbers in a non-IEEE float or a partial-precision integer layout are refused", "[h5]") {
  const std::string path = "test_h5_odd_layout.h5";
  {
    gw::h5::File f(path, gw::h5::File::Mode::kCreate);
    f.write("ok", std::vector<double>{1, 2}, "m");
    f.close();
  }
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t short_float = H5Tcopy(H5T_IEEE_F64LE);
    REQUIRE(H5Tset_fields(short_float, 63, 52, 11, 8, 44) >= 0);  // a 45-bit mantissa field from bit 8
    REQUIRE(H5Tset_offset(short_float, 0) >= 0);
    const hid_t odd_int = H5Tcopy(H5T_STD_I16LE);
    REQUIRE(H5Tset_precision(odd_int, 12) >= 0);
    const hsize_t two = 2;
    const hid_t space = H5Screate_simple(1, &two, nullptr);
    const double values[2] = {1.0, 2.0};
    for (const auto& [name, type] : {std::pair{"odd_float", short_float}, std::pair{"odd_int", odd_int}}) {
      const hid_t ds = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) >= 0);
      const hid_t attr = H5Acreate2(ds, "value", type, space, H5P_DEFAULT, H5P_DEFAULT);
      REQUIRE(H5Awrite(attr, H5T_NATIVE_DOUBLE, values) >= 0);
      H5Aclose(attr);
      H5Dclose(ds);
    }
    H5Sclose(space);
    H5Tclose(short_float);
    H5Tclose(odd_int);
    H5Fclose(file);
  }
  for (const std::string name : {"odd_float", "odd_int"}) {
    const gw::h5::File f(path, gw::h5::File::Mode::kRead);
    CHECK(f.read_double("ok") == std::vector<double>{1, 2});
    try {
      f.read_double(name);
      FAIL("no InputError for the dataset " << name);
    } catch (const gw::InputError& e) {
      CHECK(e.key() == name);
    }
    try {
      f.get_attr_doubles(name, "value");
      FAIL("no InputError for the attribute of " << name);
    } catch (const gw::InputError& e) {
      CHECK(e.key() == name + ".value");
    }
  }
  std::remove(path.c_str());
}

// libhdf5 1.10 decodes every attribute message of an object on any attribute lookup and copies the
// attribute's data (dataspace count × type size) without checking it against the message: a corrupt
// version-1 object header (no checksum) made it read far past its buffer (a fuzzer finding). Here an
// attribute's dataspace dimension is raised from 3 to 2^40 in the raw bytes (a copy would read 8 TB)
// and its name's terminator overwritten: each must be refused as a corrupt header naming the object,
// before libhdf5 decodes it.
TEST_CASE("an attribute message that does not hold its data or its name is refused before HDF5 decodes it", "[h5]") {
  const std::string path = "test_h5_attr_message.h5";
  const std::string marker = "attr_marker_name";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);  // 1.6 format: v1 headers
    const hid_t group = H5Gcreate2(file, "g", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t three = 3;
    const hid_t space = H5Screate_simple(1, &three, nullptr);
    const hid_t attr = H5Acreate2(group, marker.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    const double v[3] = {1, 2, 3};
    REQUIRE(H5Awrite(attr, H5T_NATIVE_DOUBLE, v) >= 0);
    H5Aclose(attr), H5Sclose(space), H5Gclose(group), H5Fclose(file);
  }
  std::vector<char> good;
  {
    std::ifstream in(path, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto name_at = static_cast<std::size_t>(std::search(good.begin(), good.end(), marker.begin(), marker.end()) - good.begin());
  REQUIRE(name_at < good.size());
  // Version-1 attribute message: 8 bytes of header before the name; name, datatype and dataspace each
  // padded to 8 bytes; the dataspace's first dimension 8 bytes into it.
  const std::size_t body = name_at - 8;
  const auto u16 = [&](std::size_t at) { return std::size_t(std::uint8_t(good[at])) | std::size_t(std::uint8_t(good[at + 1])) << 8; };
  const auto pad = [](std::size_t x) { return (x + 7) / 8 * 8; };
  REQUIRE(good[body] == 1);
  const std::size_t dim_at = name_at + pad(u16(body + 2)) + pad(u16(body + 4)) + 8;
  REQUIRE(good[dim_at] == 3);
  const auto check_refused = [&](std::vector<char> bytes) {
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    const gw::h5::File f(path, gw::h5::File::Mode::kRead);
    try {
      f.has_attr("g", marker);
      FAIL("no InputError");
    } catch (const gw::InputError& e) {
      CHECK(e.key() == "g");
      CHECK(std::string(e.what()).find("corrupt object header") != std::string::npos);
    }
  };
  {
    const gw::h5::File f(path, gw::h5::File::Mode::kRead);
    CHECK(f.get_attr_doubles("g", marker) == std::vector<double>{1, 2, 3});
  }
  std::vector<char> big = good;
  big[dim_at] = 0, big[dim_at + 5] = 1;  // 2^40 elements
  check_refused(big);
  std::vector<char> unterminated = good;
  for (std::size_t k = marker.size(); k < pad(u16(body + 2)); ++k) unterminated[name_at + k] = 'x';
  check_refused(unterminated);
  std::remove(path.c_str());
}

// libhdf5 1.10 decodes the datatype of every attribute of an object on any lookup, and its decoding of
// enumeration and compound types reads their values and member names without bounds (a read past a
// version-1 header, a fuzzer finding). An attribute of a class grainwave never writes (here an
// enumeration) makes the object's attributes unreadable, as a corrupt header, naming the object.
TEST_CASE("an attribute of a type grainwave does not write makes the object's attributes refused", "[h5]") {
  const std::string path = "test_h5_attr_enum.h5";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);  // v1 headers
    const hid_t group = H5Gcreate2(file, "g", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t space = H5Screate(H5S_SCALAR);
    const double x = 1.5;
    const hid_t ok = H5Acreate2(group, "x", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(H5Awrite(ok, H5T_NATIVE_DOUBLE, &x) >= 0);
    const hid_t colour = H5Tenum_create(H5T_NATIVE_INT);
    const int red = 0;
    REQUIRE(H5Tenum_insert(colour, "red", &red) >= 0);
    const hid_t odd = H5Acreate2(group, "colour", colour, space, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(H5Awrite(odd, colour, &red) >= 0);
    H5Aclose(odd), H5Aclose(ok), H5Tclose(colour), H5Sclose(space), H5Gclose(group), H5Fclose(file);
  }
  const gw::h5::File f(path, gw::h5::File::Mode::kRead);
  try {
    f.get_attr_double("g", "x");
    FAIL("no InputError");
  } catch (const gw::InputError& e) {
    CHECK(e.key() == "g");
    CHECK(std::string(e.what()).find("integer, float or string") != std::string::npos);
  }
  std::remove(path.c_str());
}

// A group of the 1.6 file format keeps its link names in a local heap whose free blocks form a list;
// libhdf5 1.10 follows that list without bound, allocating a node per block, so a list that loops back
// grows the memory until it runs out (a fuzzer finding). The heap is checked in the raw bytes first.
TEST_CASE("a group heap whose free list loops or leaves the heap is refused before HDF5 follows it", "[h5]") {
  const std::string path = "test_h5_group_heap.h5";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);  // 1.6 format: symbol tables
    const hid_t group = H5Gcreate2(file, "g", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t two = 2;
    const hid_t space = H5Screate_simple(1, &two, nullptr);
    const hid_t ds = H5Dcreate2(group, "x", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double v[2] = {3, 4};
    REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    H5Dclose(ds), H5Sclose(space), H5Gclose(group), H5Fclose(file);
  }
  std::vector<char> good;
  {
    std::ifstream in(path, std::ios::binary);
    good.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto u64 = [](const std::vector<char>& b, std::size_t at) {
    std::uint64_t x = 0;
    for (int k = 7; k >= 0; --k) x = x << 8 | std::uint8_t(b[at + k]);
    return x;
  };
  const auto put64 = [](std::vector<char>& b, std::size_t at, std::uint64_t x) {
    for (int k = 0; k < 8; ++k) b[at + k] = char(x >> (8 * k) & 0xff);
  };
  // Local heap (8-byte sizes and addresses): "HEAP", version, 3 reserved, data size, free-list head,
  // data address; a free block holds the next block's offset, then its own size.
  std::vector<std::size_t> heaps;
  const std::string sig = "HEAP";
  for (auto it = good.begin(); (it = std::search(it, good.end(), sig.begin(), sig.end())) != good.end(); ++it)
    heaps.push_back(static_cast<std::size_t>(it - good.begin()));
  REQUIRE(heaps.size() == 2);  // the root group's and g's
  const auto corrupt = [&](auto&& edit) {
    std::vector<char> bytes = good;
    int edited = 0;
    for (std::size_t h : heaps) {
      const std::uint64_t head = u64(bytes, h + 16);
      if (head != 1) edit(bytes, u64(bytes, h + 24) + head, head, u64(bytes, h + 8)), ++edited;
    }
    REQUIRE(edited > 0);  // some heap has a free block to corrupt
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  };
  const auto refused = [&](const std::string& what) {
    const gw::h5::File f(path, gw::h5::File::Mode::kRead);
    try {
      f.read_double("g/x");
      FAIL("no InputError");
    } catch (const gw::InputError& e) {
      CHECK(std::string(e.what()).find(what) != std::string::npos);
      CHECK(std::string(e.what()).find(path) != std::string::npos);
    }
  };
  {
    const gw::h5::File f(path, gw::h5::File::Mode::kRead);
    CHECK(f.read_double("g/x") == std::vector<double>{3, 4});
  }
  corrupt([&](std::vector<char>& b, std::size_t block, std::uint64_t offset, std::uint64_t) { put64(b, block, offset); });
  refused("free list that loops");
  corrupt([&](std::vector<char>& b, std::size_t block, std::uint64_t, std::uint64_t size) { put64(b, block, size - 8); });
  refused("free block outside the heap");
  corrupt([&](std::vector<char>& b, std::size_t block, std::uint64_t, std::uint64_t size) { put64(b, block + 8, size + 1); });
  refused("free block of a wrong size");
  // A data segment claiming 2^62 bytes (libhdf5 would copy prefix + size bytes as one image).
  {
    std::vector<char> bytes = good;
    for (std::size_t h : heaps) put64(bytes, h + 8, std::uint64_t{1} << 62);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  refused("data segment outside the file");
  std::remove(path.c_str());
}
