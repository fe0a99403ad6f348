// Mask builders shared by the engine's formula tests.
#pragma once

#include "engine/frame.h"

namespace fsg::test {

// A solid w x h mask whose top-left pixel is (x0, y0).
inline Mask block(int x0, int y0, int w, int h) {
  Mask m;
  m.x0 = x0;
  m.y0 = y0;
  m.width = w;
  m.height = h;
  m.bits.assign(static_cast<std::size_t>(w) * h, 1);
  return m;
}

}  // namespace fsg::test
