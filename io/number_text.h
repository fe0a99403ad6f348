// Numbers as text for messages, tables and reprs: printf's fixed and general
// forms, so that no call site keeps its own buffer (a fixed-size buffer
// truncates 1e300 at "%.3f"; these size theirs to the number).
#pragma once

#include <cstdio>
#include <string>

namespace fsg::io {

// `v` with `decimals` digits after the point, as "%.*f" ("0.310").
inline std::string fixed(double v, int decimals) {
  const int n = std::snprintf(nullptr, 0, "%.*f", decimals, v);
  std::string out(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(out.data(), out.size() + 1, "%.*f", decimals, v);
  return out;
}

// `v` with at most `significant` significant digits, as "%.*g" ("1e-07").
inline std::string general(double v, int significant) {
  const int n = std::snprintf(nullptr, 0, "%.*g", significant, v);
  std::string out(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(out.data(), out.size() + 1, "%.*g", significant, v);
  return out;
}

}  // namespace fsg::io
