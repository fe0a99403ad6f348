// Number formats of the module's reprs: short and stable (std::to_string's
// "0.912000" and full 17-digit doubles would drown the fields that matter).
#pragma once

#include "io/number_text.h"

#include <Eigen/Core>

#include <cstdio>
#include <string>

namespace fsg::py {

// Up to 6 significant digits: 525, 0.912, 1.5e-07.
inline std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// Fixed decimals, for probabilities and log-odds: 0.912, -1.20.
inline std::string fixed(double x, int decimals) { return io::fixed(x, decimals); }

// (0.00, -1.00, 0.00)
inline std::string vec3(const Eigen::Vector3d& v) {
  return "(" + fixed(v.x(), 2) + ", " + fixed(v.y(), 2) + ", " + fixed(v.z(), 2) + ")";
}

}  // namespace fsg::py
