// What `fsg look` and the REPL's `.look` print (docs/planning.md): one
// rendering of a LookAnswer, text or JSON.
#pragma once

#include "planning/look.h"

#include <nlohmann/json.hpp>

#include <string>

namespace fsg::cli {

nlohmann::json look_answer_json(const LookAnswer& a);
// `bar`: the decided probability the answer was judged with.
std::string look_answer_text(const LookAnswer& a, double bar);

}  // namespace fsg::cli
