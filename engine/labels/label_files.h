// The one place in engine/labels that touches the file system (see README.md):
// reading the WordNet dictionary files and an embeddings file.
#pragma once

#include "engine/labels/label_embeddings.h"
#include "engine/labels/wordnet.h"

#include <memory>
#include <string>

namespace fsg {

// $FSG_WORDNET_DIR when set and non-empty, else /usr/share/wordnet.
std::string default_wordnet_dir();

// Reads DIR/index.noun, DIR/data.noun and DIR/noun.exc (the last is optional).
// Throws std::runtime_error naming the file that is missing or malformed.
std::shared_ptr<const WordNetNouns> load_wordnet(const std::string& dir);

// Throws std::runtime_error naming the file (and line) on any problem.
std::shared_ptr<const LabelEmbeddings> load_label_embeddings(const std::string& path);

}  // namespace fsg
