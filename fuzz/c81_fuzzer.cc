// libFuzzer harness of rotorwake::fuzz::FuzzC81 (fuzz/targets/fuzz_targets.h).
#include <cstddef>
#include <cstdint>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)rotorwake::fuzz::FuzzC81({data, size});
  return 0;
}
