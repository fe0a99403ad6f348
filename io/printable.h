// Messages quote input (paths, labels, frame ids, query text): a control
// character in it (ESC, BEL, any other C0 or C1 control, DEL) would reach the
// user's terminal raw and could recolour, retitle or rewrite it. Every error
// and warning is passed through printable() where it is written out (the CLI's
// error and warning lines, `fsg validate`'s problems, the REPL, Python's
// exceptions), so no message needs its own escaping.
#pragma once

#include <string>
#include <string_view>

namespace fsg::io {

// `text` with each control character written as \xNN (ESC as \x1b; C1
// controls, U+0080 to U+009F, as \u00NN). Newlines and tabs, which
// multi-line messages (a caret under a query) use, are kept. Other bytes,
// valid UTF-8 or not, pass unchanged.
std::string printable(std::string_view text);

}  // namespace fsg::io
