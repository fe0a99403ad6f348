// A LookAnswer as JSON: what `fsg look --json`, the REPL's `.look` under
// `.mode json` and the viewer's /api/look all send (docs/planning.md), written
// in this one place so the three cannot drift apart.
#pragma once

#include "planning/look.h"

#include <nlohmann/json.hpp>

namespace fsg {

// {scene, decided, rows, undecided_rows, used_tentative, targets [{id, label, why}],
//  view {frame, position, look_at, distance, score, front_alignment, novelty,
//  visible_fraction, in_view [ids]} or null, reason}
nlohmann::json look_answer_json(const LookAnswer& a);

}  // namespace fsg
