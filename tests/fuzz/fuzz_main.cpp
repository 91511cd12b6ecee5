// The libFuzzer binary of one fuzz target (GW_BUILD_FUZZERS=ON, clang): GW_FUZZ_ENTRY names the entry
// function of fuzz_targets.h. How to run it: docs/fuzzing.md.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return GW_FUZZ_ENTRY(data, size);
}
