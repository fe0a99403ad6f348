// Not a fuzz target of fsg: a planted heap overflow that its seed triggers at
// once. The test FuzzGate.FailsOnAnAddressSanitizerReport runs it through
// run_fuzz.sh, which must fail (the gate once passed such a run).
#include <cstdint>
#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size >= 5 && std::memcmp(data, "CRASH", 5) == 0) {
    std::vector<std::uint8_t> v(4);
    volatile std::uint8_t x = v.data()[size];  // out of bounds: AddressSanitizer reports it
    (void)x;
  }
  return 0;
}
