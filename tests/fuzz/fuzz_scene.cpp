// libFuzzer target for the scene reader; see tests/fuzz/README.md (run.sh scene SECONDS).
#include "tests/fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  attache::fuzz::fuzz_scene(data, size);
  return 0;
}
