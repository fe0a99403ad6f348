#include "mcp/answer_json.h"

#include "query/format.h"

#include <cmath>

namespace fsg::mcp {
namespace {

using nlohmann::json;

// Four decimals: 0.1 mm for coordinates, plenty for probabilities; -0 reads 0.
double round4(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0 : r;
}

json vec(const Eigen::Vector3d& v) { return {round4(v.x()), round4(v.y()), round4(v.z())}; }

const char* kind_name(ql::StatementKind k) {
  switch (k) {
    case ql::StatementKind::Count: return "count";
    case ql::StatementKind::Explain: return "explain";
    case ql::StatementKind::Show: return "show";
    case ql::StatementKind::Path: return "path";
    default: return "find";
  }
}

// The other parents or chains of a row ("alternatives" of the query JSON), rounded.
json alternatives_json(const ql::Row& row) {
  json out = json::array();
  for (const ql::Alternative& a : row.alternatives) {
    out.push_back({{"kind", a.kind},
                   {"probability", round4(a.probability)},
                   {"id", a.id},
                   {"label", a.label},
                   {"path", ql::readable_path(a.path)},
                   {"reason", a.reason}});
  }
  return out;
}

}  // namespace

json answer_json(const ql::Result& r, std::optional<std::size_t> limit) {
  json rows = json::array();
  for (const ql::Row& row : r.rows()) {
    json ids = json::array();
    for (const ql::PathStep& s : row.path) ids.push_back(s.id);
    // The affordance of the row's node: the relation of its edge up to its parent on the path.
    std::string relation;
    for (const ql::PathStep& s : row.path)
      if (s.id == row.id && s.posterior && s.arrow == "<-") {
        relation = s.relation;
        break;
      }
    rows.push_back({{"id", row.id},
                    {"external_id", row.external_id},
                    {"label", row.label},
                    {"role", row.role},
                    {"confidence", round4(row.confidence)},
                    {"probability", round4(row.probability)},
                    {"existence", row.existence ? json(round4(*row.existence)) : json(nullptr)},
                    {"tentative", row.tentative},
                    {"centroid", vec(row.centroid)},
                    {"box_min", vec(row.box_min)},
                    {"box_max", vec(row.box_max)},
                    {"approach", {{"front", vec(row.approach.front)}, {"source", row.approach.source}}},
                    {"relation", relation},
                    {"path", row.path.empty() ? row.label + " #" + std::to_string(row.id) : ql::readable_path(row.path)},
                    {"path_ids", ids.empty() ? json::array({row.id}) : ids},
                    {"reason", row.reason.empty() ? json(nullptr) : json(row.reason)},
                    {"alternatives", alternatives_json(row)}});
  }
  // A short answer's chains just below the cut: what a planner asks about next.
  json misses = json::array();
  for (const ql::Row& m : r.near_misses())
    misses.push_back({{"id", m.id},
                      {"label", m.label},
                      {"probability", round4(m.probability)},
                      {"centroid", vec(m.centroid)},
                      {"path", ql::readable_path(m.path)},
                      {"reason", m.reason}});
  const bool counted = r.kind() == ql::StatementKind::Count;
  json out = {{"scene", r.scene()},
              {"kind", kind_name(r.kind())},
              {"frame", r.frame() == ql::GeometryFrame::World ? "world" : "scene"},
              {"count", r.total_rows()},
              {"returned", r.rows().size()},
              // Cut by the limit (a count has no rows to cut).
              {"truncated", !counted && limit && r.rows().size() == *limit && r.total_rows() > *limit},
              {"rows", std::move(rows)},
              {"near_misses", std::move(misses)}};
  if (!r.note().empty()) out["note"] = r.note();
  if (!r.text().empty()) out["text"] = r.text();
  return out;
}

}  // namespace fsg::mcp
