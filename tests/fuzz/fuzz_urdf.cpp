// libFuzzer target for the urdf reader; see tests/fuzz/README.md (run.sh urdf SECONDS).
#include "tests/fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  attache::fuzz::fuzz_urdf(data, size);
  return 0;
}
