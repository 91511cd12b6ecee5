/// \file free_space_shim.cpp
/// A preload library for the disk-check tests: statvfs() as the C library answers it, but with the free
/// space set to GW_TEST_FREE_BYTES bytes when that variable is set (LD_PRELOAD=libfree_space_shim.so), so
/// that a test can put a tool in front of a nearly full file system without filling one.
#include <dlfcn.h>
#include <sys/statvfs.h>

#include <cstdlib>

extern "C" int statvfs(const char* path, struct statvfs* buf) {
  using Statvfs = int (*)(const char*, struct statvfs*);
  static const Statvfs real = reinterpret_cast<Statvfs>(dlsym(RTLD_NEXT, "statvfs"));
  const int rc = real(path, buf);
  const char* free_bytes = std::getenv("GW_TEST_FREE_BYTES");
  if (rc == 0 && free_bytes) {
    buf->f_frsize = 1;  // available bytes = f_bavail * f_frsize
    buf->f_bavail = std::strtoull(free_bytes, nullptr, 10);
  }
  return rc;
}
