// libFuzzer target for the plan reader; see tests/fuzz/README.md (run.sh plan SECONDS).
#include "tests/fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  attache::fuzz::fuzz_plan(data, size);
  return 0;
}
