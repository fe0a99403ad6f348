#include "query/format.h"

#include "io/number_text.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fsg::ql {
namespace {

std::string fixed(double v, int p = 3) { return io::fixed(v == 0 ? 0.0 : v, p); }  // no "-0.000"

// The edge from a path step to the next: arrow, kind, posterior and, when
// asked, the relation text ("<-0.85 "pull to open" ", "<-[remote]0.90 ").
std::string edge_text(const PathStep& s, bool relations) {
  std::string out = s.arrow + (s.edge_kind == "remote" ? "[remote]" : "") + fixed(*s.posterior, 2) + " ";
  if (relations && !s.relation.empty()) out += "\"" + s.relation + "\" ";
  return out;
}

// The path by ids: each node's external id (or #id), then the edge to the next
// ("cab-1-h01 <-0.85 "pull to open" cab-1-d01"): CSV, TSV and the golden form.
std::string path_text(const Row& row, bool shorten, bool relations) {
  std::string out;
  for (const PathStep& s : row.path) {
    out += node_name(s.id, s.external_id, shorten);
    if (s.posterior) out += " " + edge_text(s, relations);
  }
  return out;
}

std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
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

std::string readable_path(const std::vector<PathStep>& steps, bool relations) {
  std::string out;
  for (const PathStep& s : steps) {
    out += s.label + " #" + std::to_string(s.id);
    if (s.posterior) out += " " + edge_text(s, relations);
  }
  return trimmed(out);
}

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
  // When set, the aligned table's cell (for people); `cell` stays the CSV/TSV one.
  std::string (*table_cell)(const Row&) = nullptr;
  // Fitting a narrow terminal leaves out columns of a lower priority first.
  int priority = 1;
  // When set, every mode (table and CSV/TSV) shows the column only for results it holds for.
  bool (*in_result_if)(const Result&) = nullptr;
  // When set, a shorter table cell for a narrow terminal (fit_to_width).
  std::string (*compact_cell)(const Row&) = nullptr;
};
bool from_all_scenes(const Result& r) { return r.all_scenes(); }
bool some_row_has_existence(const Result& r) {
  return std::any_of(r.rows().begin(), r.rows().end(), [](const Row& x) { return x.existence.has_value(); });
}
const std::vector<Column>& result_columns() {
  static const std::vector<Column> all = {
      // `in all scenes`: which scene each row is in ("kitchen #2" in the table).
      {"scene", true, [](const Row& r) { return r.scene; }, nullptr,
       [](const Row& r) { return r.scene + " #" + std::to_string(r.scene_id); }, 2, from_all_scenes},
      {"scene_id", false, [](const Row& r) { return std::to_string(r.scene_id); }, nullptr, nullptr, 1,
       from_all_scenes},
      {"id", true, [](const Row& r) { return std::to_string(r.id); }, nullptr, nullptr, 2},
      {"external_id", true, [](const Row& r) { return r.external_id.empty() ? std::string("-") : r.external_id; },
       nullptr, nullptr, 0},
      {"label", true, [](const Row& r) { return r.label; }, nullptr, nullptr, 2},
      {"role", true, [](const Row& r) { return r.role; }, nullptr, nullptr, 0},
      {"centroid", true, [](const Row& r) { return vec_cell(r.centroid); }},
      {"box_min", false, [](const Row& r) { return vec_cell(r.box_min); }},
      {"box_max", false, [](const Row& r) { return vec_cell(r.box_max); }},
      {"score", false, [](const Row& r) { return fixed(r.score); }},
      {"conf", true, [](const Row& r) { return fixed(r.confidence); }, nullptr, nullptr, 2},
      {"exist", true, [](const Row& r) { return r.existence ? fixed(*r.existence) : std::string("-"); },
       some_row_has_existence, nullptr, 2},
      // The answer probability; the table shows it when it can differ from conf (some node has a P(exists)).
      {"p", true, [](const Row& r) { return fixed(r.probability); }, some_row_has_existence, nullptr, 2},
      {"view_dependent", false, [](const Row& r) { return std::string(r.view_dependent ? "true" : "false"); }},
      {"tentative", false, [](const Row& r) { return std::string(r.tentative ? "true" : "false"); }},
      {"approach_front", false, [](const Row& r) { return vec_cell(r.approach.front); }},
      {"approach_source", false, [](const Row& r) { return r.approach.source; }},
      // Why the row's decision is not clear ("" when it is); the table marks such rows "(uncertain)".
      {"reason", false, [](const Row& r) { return r.reason; }},
      // Full ids for programs; labels and store ids for people ("knob #16 <-0.80 ... control panel #15").
      {"path", true, [](const Row& r) { return trimmed(path_text(r, false, true)); }, nullptr,
       [](const Row& r) { return readable_path(r.path); }, 2, nullptr,
       [](const Row& r) { return readable_path(r.path, false); }},
  };
  return all;
}

// "near miss: knob #20 p=0.279: 1 edge below p >= 0.5: knob #20 <-0.31 drawer #10", one line each.
std::string near_miss_lines(const Result& r) {
  std::string out;
  for (const Row& m : r.near_misses())
    out += "near miss: " + m.label + " #" + std::to_string(m.id) + " p=" + fixed(m.probability) + ": " + m.reason + "\n";
  return out;
}

std::string footer(const Result& r) {
  return "(" + std::to_string(r.total_rows()) + (r.total_rows() == 1 ? " row" : " rows") + ")\n" +
         (r.note().empty() ? "" : "note: " + r.note() + "\n") + near_miss_lines(r);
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
    if ((!c.in_result_if || c.in_result_if(r)) && (all_fields || (c.in_table && (!c.in_table_if || c.in_table_if(r)))))
      shown.push_back(&c);
  for (const Column* c : shown) t.columns.push_back(c->name), t.priority.push_back(c->priority);
  for (const Row& row : r.rows()) {
    std::vector<std::string> cells;
    std::vector<std::string> compact;
    for (const Column* c : shown) {
      cells.push_back(!all_fields && c->table_cell ? c->table_cell(row) : c->cell(row));
      compact.push_back(!all_fields && c->compact_cell ? c->compact_cell(row) : "");
    }
    // The aligned table marks view-dependent and tentative rows after the path instead of columns.
    for (std::vector<std::string>* v : {&cells, &compact}) {
      if (v->back().empty()) continue;
      if (!all_fields && row.view_dependent) v->back() += "  (reference view)";
      if (!all_fields && row.tentative) v->back() += "  (tentative)";
      if (!all_fields && row.uncertain())
        v->back() += "  (uncertain" +
                     (row.alternatives.empty() ? std::string()
                                               : ", " + std::to_string(row.alternatives.size()) +
                                                     (row.alternatives.size() == 1 ? " alternative" : " alternatives")) +
                     ")";
    }
    t.rows.push_back(std::move(cells));
    t.compact.push_back(std::move(compact));
  }
  return t;
}

std::string format_result(const Result& r, OutputMode mode, bool headers, std::size_t max_width) {
  if (mode == OutputMode::Json) return format_json(r);
  if (!r.ok()) return "error: " + r.error() + "\n";
  if (machine_readable(mode)) return render_table(result_table(r, true), mode, headers);
  if (r.kind() == StatementKind::Count && mode == OutputMode::Table) {
    return std::to_string(r.count()) + "\n" + (!r.note().empty() && r.count() == 0 ? "note: " + r.note() + "\n" : "") +
           near_miss_lines(r);
  }
  std::string out = r.text();
  if (r.kind() == StatementKind::Show) return out + (r.note().empty() ? "" : "note: " + r.note() + "\n");
  const TextTable t = result_table(r, false);
  if (!t.rows.empty()) out += render_table(t, mode, headers, max_width);
  return out + (r.kind() == StatementKind::Count ? (r.note().empty() ? "" : "note: " + r.note() + "\n") : footer(r));
}


namespace {

nlohmann::json path_json(const std::vector<PathStep>& steps) {
  nlohmann::json path = nlohmann::json::array();
  for (const PathStep& s : steps) {
    nlohmann::json step = {{"id", s.id}, {"external_id", s.external_id}, {"label", s.label}, {"role", s.role},
                           {"term", s.term}, {"label_score", s.label_score}, {"label_from_votes", s.label_from_votes}};
    if (s.posterior)
      step["edge"] = {{"posterior", *s.posterior}, {"kind", s.edge_kind}, {"arrow", s.arrow}, {"relation", s.relation}};
    path.push_back(step);
  }
  return path;
}

nlohmann::json text_or_null(const std::string& s) { return s.empty() ? nlohmann::json(nullptr) : nlohmann::json(s); }

nlohmann::json row_json(const Result& r, const Row& row) {
    const nlohmann::json path = path_json(row.path);
    nlohmann::json alternatives = nlohmann::json::array();
    for (const Alternative& a : row.alternatives)
      alternatives.push_back({{"kind", a.kind},
                              {"probability", a.probability},
                              {"id", a.id},
                              {"label", a.label},
                              {"path", path_json(a.path)},
                              {"reason", a.reason}});
    nlohmann::json jr = {{"scene", row.scene},
                         {"scene_id", row.scene_id},
                         {"id", row.id},
                         {"external_id", row.external_id},
                         {"label", row.label},
                         {"role", row.role},
                         {"centroid", vec(row.centroid)},
                         {"box_min", vec(row.box_min)},
                         {"box_max", vec(row.box_max)},
                         {"score", row.score},
                         {"confidence", row.confidence},
                         {"probability", row.probability},
                         {"view_dependent", row.view_dependent},
                         {"existence", row.existence ? nlohmann::json(*row.existence) : nlohmann::json(nullptr)},
                         {"tentative", row.tentative},
                         {"approach", frame_json(row.approach)},
                         {"path", path},
                         {"reason", text_or_null(row.reason)},
                         {"alternatives", alternatives}};
    // In the world frame the box is no longer axis-aligned: the exact one too.
    if (r.frame() == GeometryFrame::World) {
      const Eigen::Quaterniond& q = row.box_rotation;
      jr["oriented_box"] = {{"center", vec(row.box_center)},
                            {"half_extents", vec(row.box_half_extents)},
                            {"rotation_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
    }
    return jr;
}

}  // namespace

nlohmann::json result_json(const Result& r) {
  nlohmann::json j;
  if (!r.ok()) {
    j["error"] = r.error();
    return j;
  }
  j["scene"] = r.all_scenes() ? nlohmann::json(nullptr) : nlohmann::json(r.scene());
  j["all_scenes"] = r.all_scenes();
  j["kind"] = kind_name(r.kind());
  j["rows"] = nlohmann::json::array();
  for (const Row& row : r.rows()) j["rows"].push_back(row_json(r, row));
  // A short answer's chains just below the cut, each with its "reason".
  j["near_misses"] = nlohmann::json::array();
  for (const Row& m : r.near_misses()) j["near_misses"].push_back(row_json(r, m));
  j["frame"] = r.frame() == GeometryFrame::World ? "world" : "scene";
  j["count"] = r.total_rows();
  j["note"] = r.note().empty() ? nlohmann::json(nullptr) : nlohmann::json(r.note());
  // An empty answer's "did you mean": [{"term": "handel", "labels": ["handle"]}].
  j["suggestions"] = nlohmann::json::array();
  for (const LabelSuggestion& s : r.suggestions()) j["suggestions"].push_back({{"term", s.term}, {"labels", s.labels}});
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
      if (r.all_scenes()) o << row.scene << ": ";
      o << node_name(row.id, row.external_id, true) << " " << row.label << " [" << row.role << "] conf=" << fixed(row.confidence);
      if (fixed(row.probability) != fixed(row.confidence)) o << " p=" << fixed(row.probability);
      if (row.view_dependent) o << " view";
      if (row.tentative) o << " tentative";
      if (row.path.size() > 1) o << " path: " << path_text(row, true, false);
      o << "\n";
      if (row.uncertain()) o << "  uncertain: " << row.reason << "\n";
      for (const Alternative& a : row.alternatives)
        o << "  alternative (" << a.kind << ") p=" << fixed(a.probability) << ": " << readable_path(a.path) << "\n";
    }
    if (r.rows().empty()) o << "(no rows)\n";
  }
  if (!r.note().empty()) o << "note: " << r.note() << "\n";
  o << near_miss_lines(r);
  return o.str();
}

}  // namespace fsg::ql
