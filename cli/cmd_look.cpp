// `fsg look DB "QUERY" [--scene S] [--decided P] [--random SEED] [--camera WxH[@F]] [--json]`:
// the nodes an answer is unsure about and where to look to decide them
// (docs/planning.md).
#include "cli/command.h"
#include "cli/common.h"
#include "cli/look_output.h"
#include "planning/look.h"
#include "planning/look_camera.h"

#include <cstdio>
#include <iostream>

namespace fsg::cli {

Command look_command() {
  CommandSpec spec{"look",
                   "DB \"QUERY\" [--scene S] [--decided P] [--random SEED] [--camera WxH[@F]] [--json]",
                   "Say which nodes of a query's answer the map is unsure about and propose a camera\n"
                   "pose (scene frame) from which to see them well: facing their front, from a\n"
                   "direction not yet observed, unoccluded, outside stored geometry, near enough\n"
                   "for the detector. An empty answer is retried with tentative nodes. See\n"
                   "docs/planning.md.",
                   {{"scene", "S", "scene (name or id) when the query has no `in scene`"},
                    {"decided", "P", "an edge or node at p >= P is decided (default 0.85, docs/planning.md)"},
                    {"random", "SEED", "a random feasible pose at the best one's distance (the baseline)"},
                    {"camera", "WxH[@F]", "the camera taking the view, px (default 640x480@525; no @F: F = 525 W / 640)"},
                    {"json", "", "print a JSON object"}},
                   2,
                   2};
  return {spec, [](const Args& a) {
            LookSettings settings;
            settings.decided_probability = a.double_or("decided", kDefaultDecidedProbability);
            if (!(settings.decided_probability > 0.0 && settings.decided_probability <= 1.0))
              throw UsageError("fsg look: --decided must be in (0, 1]");
            if (a.value("random")) {
              const long long seed = a.int_or("random", 0);
              if (seed < 0 || seed > 0xffffffffLL) throw UsageError("fsg look: --random takes a seed in 0..4294967295");
              settings.random_seed = static_cast<std::uint32_t>(seed);
            }
            if (const auto camera = a.value("camera")) {
              try {
                set_look_camera(settings.views, *camera, "fsg look: --camera");
              } catch (const LookError& e) {
                throw UsageError(e.what());
              }
            }
            require_database_file(a.positional(0));
            ql::QueryOptions options;
            options.scene = a.value("scene");
            LookAnswer answer;
            try {
              answer = look(a.positional(0), a.positional(1), options, settings);
            } catch (const LookError& e) {
              throw CommandError(e.what());
            }
            if (a.has("json")) print_json(look_answer_json(answer));
            else std::cout << look_answer_text(answer, settings.decided_probability);
            return kExitOk;
          }};
}

}  // namespace fsg::cli
