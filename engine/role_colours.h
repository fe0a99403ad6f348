// The one colour per node role that every picture of a graph uses: the DOT and
// PLY exports (storage/interchange) and the viewer page, which reads them from
// /api/config (web/README.md), so an export and the viewer never disagree.
// Tableau 10's blue, orange and green: distinct for the common colour-vision
// deficiencies, and readable on the viewer's dark and Graphviz's white background.
#pragma once

#include "engine/graph.h"

#include <cstdint>
#include <cstdio>
#include <string>

namespace fsg {

struct RoleColour {
  std::uint8_t r, g, b;
};

constexpr RoleColour role_colour(Role role) {
  switch (role) {
    case Role::Object: return {0x4e, 0x79, 0xa7};   // blue
    case Role::Carrier: return {0xf2, 0x8e, 0x2b};  // orange
    case Role::Unit: return {0x59, 0xa1, 0x4f};     // green
  }
  return {0x88, 0x88, 0x88};
}

// "#4e79a7": the form DOT and CSS take.
inline std::string role_colour_hex(Role role) {
  const RoleColour c = role_colour(role);
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

}  // namespace fsg
