// libFuzzer target: the .npz / .npy reader (io/npy.h). The input is tried as
// an .npz archive (every member read) and, when it starts with the .npy magic,
// as a bare .npy array. Each must work or raise io::InputError; an accepted
// array's data must be exactly as long as its shape says, and every element
// must be readable.
#include "io/npy.h"

#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void check(const fsg::io::NpyArray& a) {
  std::size_t n = 1;
  for (std::size_t d : a.shape()) n *= d;
  if (n != a.count()) std::abort();
  // Touch the first and last element: both must be inside the data.
  if (n > 0) {
    (void)a.number(0);
    (void)a.number(n - 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fsg::io::NpyLimits limits;
  limits.max_array_bytes = 64u << 20;  // the fuzzer's 2 GB budget stays far away
  limits.max_total_bytes = 128u << 20;
  try {
    const auto z = fsg::io::NpzArchive::from_bytes(bytes, "fuzz.npz", limits);
    for (const std::string& name : z.names()) {
      try {
        check(z.read(name));
      } catch (const fsg::io::InputError&) {
      }
    }
  } catch (const fsg::io::InputError&) {
  }
  if (bytes.rfind("\x93NUMPY", 0) == 0) {
    try {
      check(fsg::io::parse_npy(bytes, "fuzz.npy", limits));
    } catch (const fsg::io::InputError&) {
    }
  }
  return 0;
}
