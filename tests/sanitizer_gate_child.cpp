// A planted bug for the sanitizer gate test (tests/test_sanitizer_gate.cpp),
// built only in the sanitizer build: `asan` overflows a heap block, `ubsan`
// overflows a signed int. Either report must end the process with
// FSG_SANITIZER_EXIT_CODE (tests/sanitizer_defaults.cpp), not 1.
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  if (!std::strcmp(argv[1], "asan")) {
    std::unique_ptr<int[]> block(new int[4]());
    volatile int i = 4;
    block[i] = 1;
    std::printf("%d\n", block[0]);
    return 0;
  }
  if (!std::strcmp(argv[1], "ubsan")) {
    volatile int x = INT_MAX;
    x = x + argc;
    std::printf("%d\n", x);
    return 0;
  }
  return 2;
}
