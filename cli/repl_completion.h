// Tab completion in `fsg repl`: the words that may come at the cursor, read
// from the statement typed so far (not every word the shell knows): at the
// start a statement word, a label or a meta command; after an arrow or a
// predicate a label of the scene; after a term the arrows, predicates, and /
// or and `in scene`; inside `[...]` the selector or edge words, inside `{...}`
// attributes and comparisons; after `show` / `path` node references; after a
// meta command its arguments (scenes, modes, on/off, file names).
#pragma once

#include <string>
#include <vector>

namespace fsg::cli {

struct CompletionVocabulary {
  std::vector<std::string> labels;     // the current scene's labels, those of several words quoted
  std::vector<std::string> node_refs;  // "#12" and external ids of the current scene
  std::vector<std::string> scenes;     // scene names, quoted when they hold a space
  std::vector<std::string> meta_commands;
};

struct Completion {
  std::vector<std::string> words;
  bool files{false};  // a file name comes here (.read, .output, .once)
};

// `before`: the statement up to the start of the word being completed (lines of
// a continued statement joined by '\n').
Completion complete_at(const std::string& before, const CompletionVocabulary& v);

}  // namespace fsg::cli
