// The procedural scene kinds of `fsg synth` (docs/simulator.md).
#pragma once

#include "ingest/sim/sim_scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace fsg::sim {

const std::vector<std::string>& scene_kinds();  // kitchen, bedroom, tabletop
// Throws std::invalid_argument for an unknown kind. Same (kind, seed): same scene.
SimScene make_scene(const std::string& kind, std::uint64_t seed);

SimScene make_kitchen(std::uint64_t seed);
SimScene make_bedroom(std::uint64_t seed);
SimScene make_tabletop(std::uint64_t seed);

}  // namespace fsg::sim
