#include "query/format.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fsg::ql {
namespace {

std::string fixed(double v, int p = 3) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(p) << (v == 0 ? 0.0 : v);  // no "-0.000"
  return o.str();
}

// The path: each node, then the edge to the next (arrow, kind, posterior and,
// in the table, the relation text: "#5 <-0.85 "pull to open" #4").
std::string path_text(const Row& row, bool shorten, bool relations) {
  std::string out;
  for (const PathStep& s : row.path) {
    out += node_name(s.id, s.external_id, shorten);
    if (!s.posterior) continue;
    out += " " + s.arrow + (s.edge_kind == "remote" ? "[remote]" : "") + fixed(*s.posterior, 2) + " ";
    if (relations && !s.relation.empty()) out += "\"" + s.relation + "\" ";
  }
  return out;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json frame_json(const NodeFrame& f) {
  return {{"front", vec(f.front)}, {"right", vec(f.right)}, {"up", vec(f.up)}, {"source", f.source}};
}

const char* kind_name(StatementKind k) {
  switch (k) {
    case StatementKind::Find: return "find";
    case StatementKind::Count: return "count";
    case StatementKind::Explain: return "explain";
    case StatementKind::Show: return "show";
    case StatementKind::Path: return "path";
  }
  return "?";
}

}  // namespace

std::string node_name(std::int64_t id, const std::string& ext, bool shorten) {
  if (ext.empty()) return "#" + std::to_string(id);
  return shorten && ext.size() >= 32 ? ext.substr(0, 8) : ext;  // UUIDs: the first 8 hex digits
}

namespace {

std::string vec_cell(const Eigen::Vector3d& v) { return fixed(v.x()) + "," + fixed(v.y()) + "," + fixed(v.z()); }

// One entry per row field: a new Row field is one more line here.
struct Column {
  const char* name;
  bool in_table;  // shown by the aligned table (and box, markdown); CSV/TSV show every column
  std::string (*cell)(const Row&);
  // When set, the aligned table shows the column only for results it holds for.
  bool (*in_table_if)(const Result&) = nullptr;
};
bool some_row_has_existence(const Result& r) {
  return std::any_of(r.rows().begin(), r.rows().end(), [](const Row& x) { return x.existence.has_value(); });
}
const std::vector<Column>& result_columns() {
  static const std::vector<Column> all = {
      {"id", true, [](const Row& r) { return std::to_string(r.id); }},
      {"external_id", true, [](const Row& r) { return r.external_id.empty() ? std::string("-") : r.external_id; }},
      {"label", true, [](const Row& r) { return r.label; }},
      {"role", true, [](const Row& r) { return r.role; }},
      {"centroid", true, [](const Row& r) { return vec_cell(r.centroid); }},
      {"box_min", false, [](const Row& r) { return vec_cell(r.box_min); }},
      {"box_max", false, [](const Row& r) { return vec_cell(r.box_max); }},
      {"score", false, [](const Row& r) { return fixed(r.score); }},
      {"conf", true, [](const Row& r) { return fixed(r.confidence); }},
      {"exist", true, [](const Row& r) { return r.existence ? fixed(*r.existence) : std::string("-"); },
       some_row_has_existence},
      {"view_dependent", false, [](const Row& r) { return std::string(r.view_dependent ? "true" : "false"); }},
      {"tentative", false, [](const Row& r) { return std::string(r.tentative ? "true" : "false"); }},
      {"approach_front", false, [](const Row& r) { return vec_cell(r.approach.front); }},
      {"approach_source", false, [](const Row& r) { return r.approach.source; }},
      {"path", true,
       [](const Row& r) {
         std::string p = path_text(r, false, true);
         while (!p.empty() && p.back() == ' ') p.pop_back();
         return p;
       }},
  };
  return all;
}

std::string footer(const Result& r) {
  return "(" + std::to_string(r.total_rows()) + (r.total_rows() == 1 ? " row" : " rows") + ")\n" +
         (r.note().empty() ? "" : "note: " + r.note() + "\n");
}

}  // namespace

TextTable result_table(const Result& r, bool all_fields) {
  TextTable t;
  if (r.kind() == StatementKind::Count) {
    t.columns = {"count"};
    t.rows = {{std::to_string(r.count())}};
    return t;
  }
  std::vector<const Column*> shown;
  for (const Column& c : result_columns())
    if (all_fields || (c.in_table && (!c.in_table_if || c.in_table_if(r)))) shown.push_back(&c);
  for (const Column* c : shown) t.columns.push_back(c->name);
  for (const Row& row : r.rows()) {
    std::vector<std::string> cells;
    for (const Column* c : shown) cells.push_back(c->cell(row));
    // The aligned table marks view-dependent and tentative rows after the path instead of columns.
    if (!all_fields && row.view_dependent) cells.back() += "  (reference view)";
    if (!all_fields && row.tentative) cells.back() += "  (tentative)";
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string format_result(const Result& r, OutputMode mode, bool headers) {
  if (mode == OutputMode::Json) return format_json(r);
  if (!r.ok()) return "error: " + r.error() + "\n";
  if (machine_readable(mode)) return render_table(result_table(r, true), mode, headers);
  if (r.kind() == StatementKind::Count && mode == OutputMode::Table) {
    return std::to_string(r.count()) + "\n" + (!r.note().empty() && r.count() == 0 ? "note: " + r.note() + "\n" : "");
  }
  std::string out = r.text();
  if (r.kind() == StatementKind::Show) return out + (r.note().empty() ? "" : "note: " + r.note() + "\n");
  const TextTable t = result_table(r, false);
  if (!t.rows.empty()) out += render_table(t, mode, headers);
  return out + (r.kind() == StatementKind::Count ? (r.note().empty() ? "" : "note: " + r.note() + "\n") : footer(r));
}


nlohmann::json result_json(const Result& r) {
  nlohmann::json j;
  if (!r.ok()) {
    j["error"] = r.error();
    return j;
  }
  j["scene"] = r.scene();
  j["kind"] = kind_name(r.kind());
  j["rows"] = nlohmann::json::array();
  for (const Row& row : r.rows()) {
    nlohmann::json path = nlohmann::json::array();
    for (const PathStep& s : row.path) {
      nlohmann::json step = {{"id", s.id}, {"external_id", s.external_id}, {"label", s.label}, {"role", s.role},
                             {"term", s.term}};
      if (s.posterior)
        step["edge"] = {{"posterior", *s.posterior}, {"kind", s.edge_kind}, {"arrow", s.arrow}, {"relation", s.relation}};
      path.push_back(step);
    }
    nlohmann::json jr = {{"id", row.id},
                         {"external_id", row.external_id},
                         {"label", row.label},
                         {"role", row.role},
                         {"centroid", vec(row.centroid)},
                         {"box_min", vec(row.box_min)},
                         {"box_max", vec(row.box_max)},
                         {"score", row.score},
                         {"confidence", row.confidence},
                         {"view_dependent", row.view_dependent},
                         {"existence", row.existence ? nlohmann::json(*row.existence) : nlohmann::json(nullptr)},
                         {"tentative", row.tentative},
                         {"approach", frame_json(row.approach)},
                         {"path", path}};
    // In the world frame the box is no longer axis-aligned: the exact one too.
    if (r.frame() == GeometryFrame::World) {
      const Eigen::Quaterniond& q = row.box_rotation;
      jr["oriented_box"] = {{"center", vec(row.box_center)},
                            {"half_extents", vec(row.box_half_extents)},
                            {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
    }
    j["rows"].push_back(std::move(jr));
  }
  j["frame"] = r.frame() == GeometryFrame::World ? "world" : "scene";
  j["count"] = r.total_rows();
  j["note"] = r.note().empty() ? nlohmann::json(nullptr) : nlohmann::json(r.note());
  if (!r.text().empty()) j["text"] = r.text();
  return j;
}

std::string format_json(const Result& r) { return result_json(r).dump(2) + "\n"; }

std::string format_compact(const Result& r) {
  if (!r.ok()) return "error: " + r.error() + "\n";
  std::ostringstream o;
  if (r.kind() == StatementKind::Count) {
    o << "count: " << r.count() << "\n";
  } else if (r.kind() == StatementKind::Explain || r.kind() == StatementKind::Path) {
    o << r.text();
  }
  if (r.kind() != StatementKind::Count && r.kind() != StatementKind::Explain) {
    for (const Row& row : r.rows()) {
      o << node_name(row.id, row.external_id, true) << " " << row.label << " [" << row.role << "] conf=" << fixed(row.confidence);
      if (row.view_dependent) o << " view";
      if (row.tentative) o << " tentative";
      if (row.path.size() > 1) o << " path: " << path_text(row, true, false);
      o << "\n";
    }
    if (r.rows().empty()) o << "(no rows)\n";
  }
  if (!r.note().empty()) o << "note: " << r.note() << "\n";
  return o.str();
}

}  // namespace fsg::ql
