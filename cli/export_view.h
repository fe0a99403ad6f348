// What `fsg export`'s pictures (dot, svg, png) and PLY draw. By default the
// nodes queries answer: retired nodes (merged into another) and tentative ones
// (P(exists) below the ingest's threshold) are left out, with the edges that
// touch them. --retired / --tentative draw them too, marked: in DOT dashed
// (retired) or dotted (tentative) and grey, their label saying why, with a
// legend; in PLY their points faded toward grey. (The JSON export is the
// interchange format and always holds every node.)
#pragma once

#include "engine/graph.h"

#include <map>
#include <string>

namespace fsg::cli {

struct HiddenNodes {
  bool show_retired{false};
  bool show_tentative{false};
  // Why each retired or tentative node of the graph is hidden from answers:
  // "retired: merged into #68", "tentative: P(exists) 0.31".
  std::map<NodeId, std::string> why;
  std::size_t retired{0}, tentative{0};  // how many the graph holds
  std::size_t left_out() const { return (show_retired ? 0 : retired) + (show_tentative ? 0 : tentative); }
};

// Finds the graph's retired and tentative nodes; `merged_into` names the
// survivor of a retired node (kNoNode: unknown).
HiddenNodes find_hidden_nodes(const SceneGraph& g, const std::map<NodeId, NodeId>& merged_into, bool show_retired,
                              bool show_tentative);

// Removes the hidden nodes that are not to be drawn, and the edges touching them.
void drop_hidden_nodes(SceneGraph& g, const HiddenNodes& hidden);

// The DOT of export_dot() with the drawn retired and tentative nodes marked
// and a legend for them (unchanged when none is drawn).
std::string mark_hidden_in_dot(const std::string& dot, const SceneGraph& g, const HiddenNodes& hidden);

// The PLY of export_ply() with the points of drawn retired and tentative nodes
// faded toward grey (the `node` property names each point's node).
std::string fade_hidden_in_ply(const std::string& ply, const HiddenNodes& hidden);

// "; left out: 4 tentative, 24 retired (--tentative, --retired draw them)", or "".
std::string left_out_text(const HiddenNodes& hidden);

}  // namespace fsg::cli
