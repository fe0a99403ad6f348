// Not a fuzz target of fsg: planted undefined behaviour (signed overflow) that
// its seed triggers at once. FuzzGate.FailsOnAnUndefinedBehaviourReport runs
// it through run_fuzz.sh, which must fail.
#include <climits>
#include <cstdint>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size >= 2 && std::memcmp(data, "UB", 2) == 0) {
    volatile int big = INT_MAX;
    volatile int sum = big + static_cast<int>(size);  // overflows: UBSan reports it
    (void)sum;
  }
  return 0;
}
