#include "cli/export_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace fsg::cli {
namespace {

constexpr const char* kFadedLine = "#9E9E9E";  // the outline of a node that answers no query
constexpr const char* kFadedText = "#8A8A8A";

bool drawn(const HiddenNodes& h, const Node& n) {
  if (n.status == NodeStatus::Retired) return h.show_retired;
  if (n.tentative) return h.show_tentative;
  return true;
}

// A DOT string literal (one line; \n in `s` stays DOT's line break).
std::string dot_quoted(const std::string& s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '\r') continue;
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

HiddenNodes find_hidden_nodes(const SceneGraph& g, const std::map<NodeId, NodeId>& merged_into, bool show_retired,
                              bool show_tentative) {
  HiddenNodes h;
  h.show_retired = show_retired;
  h.show_tentative = show_tentative;
  for (const Node& n : g.nodes) {
    if (n.status == NodeStatus::Retired) {
      // Where it is now: on through later merges (as `fsg show` follows them), bounded against a loop.
      NodeId now = kNoNode;
      auto it = merged_into.find(n.id);
      for (std::size_t step = 0; step <= merged_into.size() && it != merged_into.end() && it->second != kNoNode; ++step) {
        now = it->second;
        it = merged_into.find(now);
      }
      h.why[n.id] = now != kNoNode ? "retired: merged into #" + std::to_string(now) : std::string("retired");
      ++h.retired;
    } else if (n.tentative) {
      char p[32] = "";
      if (n.existence) std::snprintf(p, sizeof p, " %.2f", *n.existence);
      h.why[n.id] = std::string("tentative: P(exists)") + (n.existence ? p : " below the threshold");
      ++h.tentative;
    }
  }
  return h;
}

void drop_hidden_nodes(SceneGraph& g, const HiddenNodes& hidden) {
  std::set<NodeId> gone;
  for (const Node& n : g.nodes)
    if (!drawn(hidden, n)) gone.insert(n.id);
  if (gone.empty()) return;
  g.nodes.erase(std::remove_if(g.nodes.begin(), g.nodes.end(), [&](const Node& n) { return gone.count(n.id) > 0; }),
                g.nodes.end());
  g.edges.erase(std::remove_if(g.edges.begin(), g.edges.end(),
                               [&](const Edge& e) { return gone.count(e.child_id) || gone.count(e.parent_id); }),
                g.edges.end());
  g.geometry.erase(std::remove_if(g.geometry.begin(), g.geometry.end(), [&](const auto& p) { return gone.count(p.first) > 0; }),
                   g.geometry.end());
}

std::string mark_hidden_in_dot(const std::string& dot, const SceneGraph& g, const HiddenNodes& hidden) {
  std::ostringstream marks;
  bool retired = false, tentative = false;
  for (const Node& n : g.nodes) {
    const auto why = hidden.why.find(n.id);
    if (why == hidden.why.end() || !drawn(hidden, n)) continue;
    const bool is_retired = n.status == NodeStatus::Retired;
    (is_retired ? retired : tentative) = true;
    // A node named again takes these attributes over the ones export_dot gave it.
    const std::string style = std::string(n.role == Role::Carrier ? "rounded," : "") + (is_retired ? "dashed" : "dotted");
    marks << "  n" << n.id << " [label="
          << dot_quoted(n.label + "\n" + to_string(n.role) + " #" + std::to_string(n.id) + "\n" + why->second)
          << ", style=\"" << style << "\", color=\"" << kFadedLine << "\", fontcolor=\"" << kFadedText << "\"];\n";
  }
  if (!retired && !tentative) return dot;
  marks << "  subgraph cluster_legend {\n    label=\"not in query answers\";\n    fontname=\"Helvetica\";\n"
           "    fontsize=9;\n    color=\"#BBBBBB\";\n";
  auto legend = [&](const char* name, const char* style, const char* text) {
    marks << "    " << name << " [label=\"" << text << "\", shape=box, style=\"" << style << "\", color=\"" << kFadedLine
          << "\", fontcolor=\"" << kFadedText << "\", width=0.75, height=0.5];\n";
  };
  if (retired) legend("legend_retired", "dashed", "retired: merged into another node");
  if (tentative) legend("legend_tentative", "dotted", "tentative: P(exists) below the threshold");
  marks << "  }\n";
  const std::size_t close = dot.rfind('}');
  if (close == std::string::npos) return dot;
  return dot.substr(0, close) + marks.str() + dot.substr(close);
}

std::string fade_hidden_in_ply(const std::string& ply, const HiddenNodes& hidden) {
  const std::string end_header = "end_header\n";
  const std::size_t body = ply.find(end_header);
  if (body == std::string::npos || hidden.why.empty()) return ply;
  std::string header = ply.substr(0, body);
  const std::string comment = "comment retired and tentative nodes (not in query answers) faded toward grey\n";
  const std::size_t element = header.find("element vertex");
  header.insert(element == std::string::npos ? header.size() : element, comment);
  std::ostringstream out;
  out << header << end_header;
  std::istringstream lines(ply.substr(body + end_header.size()));
  std::string line;
  while (std::getline(lines, line)) {
    // x y z red green blue node
    std::istringstream f(line);
    std::string x, y, z;
    int r = 0, gr = 0, b = 0;
    long long id = 0;
    if (!(f >> x >> y >> z >> r >> gr >> b >> id) || !hidden.why.count(static_cast<NodeId>(id))) {
      out << line << "\n";
      continue;
    }
    auto fade = [](int c) { return static_cast<int>(std::lround(0.35 * c + 0.65 * 200)); };
    out << x << ' ' << y << ' ' << z << ' ' << fade(r) << ' ' << fade(gr) << ' ' << fade(b) << ' ' << id << "\n";
  }
  return out.str();
}

std::string left_out_text(const HiddenNodes& h) {
  std::string parts, flags;
  if (!h.show_tentative && h.tentative) parts += std::to_string(h.tentative) + " tentative", flags += "--tentative";
  if (!h.show_retired && h.retired) {
    parts += (parts.empty() ? "" : ", ") + std::to_string(h.retired) + " retired";
    flags += std::string(flags.empty() ? "" : ", ") + "--retired";
  }
  if (parts.empty()) return "";
  return "; left out: " + parts + " (" + flags + (flags.find(',') != std::string::npos ? " draw them" : " draws them") + ")";
}

}  // namespace fsg::cli
