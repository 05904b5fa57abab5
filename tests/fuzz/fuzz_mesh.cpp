// libFuzzer target for the mesh reader; see tests/fuzz/README.md (run.sh mesh SECONDS).
#include "tests/fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  attache::fuzz::fuzz_mesh(data, size);
  return 0;
}
