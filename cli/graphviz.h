// Rendering DOT with Graphviz (an optional dependency: `fsg export --format
// svg|png` needs the `dot` program on PATH; everything else works without it).
#pragma once

#include <string>

namespace fsg::cli {

// Runs `dot -T<format>` on `dot_text`, writing to `out_path` ("-": standard
// output). Throws CommandError when dot is missing or fails.
void render_with_graphviz(const std::string& dot_text, const std::string& format, const std::string& out_path);

}  // namespace fsg::cli
