// What `fsg look` and the REPL's `.look` print (docs/planning.md): one
// rendering of a LookAnswer, text here, JSON in planning/look_json.h (shared
// with the viewer's /api/look).
#pragma once

#include "planning/look.h"
#include "planning/look_json.h"

#include <string>

namespace fsg::cli {

// `bar`: the decided probability the answer was judged with.
std::string look_answer_text(const LookAnswer& a, double bar);

}  // namespace fsg::cli
