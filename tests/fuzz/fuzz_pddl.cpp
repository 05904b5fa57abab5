// libFuzzer target for the pddl reader; see tests/fuzz/README.md (run.sh pddl SECONDS).
#include "tests/fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  attache::fuzz::fuzz_pddl(data, size);
  return 0;
}
