#include "query/format.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>

namespace fsg::ql {
namespace {

std::string fixed(double v, int p = 3) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(p) << (v == 0 ? 0.0 : v);  // no "-0.000"
  return o.str();
}

std::string path_text(const Row& row, bool shorten) {
  std::string out;
  for (const PathStep& s : row.path) {
    out += node_name(s.id, s.external_id, shorten);
    if (s.posterior) out += " " + s.arrow + (s.edge_kind == "remote" ? "[remote]" : "") + fixed(*s.posterior, 2) + " ";
  }
  return out;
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

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::string node_name(std::int64_t id, const std::string& ext, bool shorten) {
  if (ext.empty()) return "#" + std::to_string(id);
  return shorten && ext.size() >= 32 ? ext.substr(0, 8) : ext;  // UUIDs: the first 8 hex digits
}

std::string format_table(const Result& r) {
  if (!r.ok()) return "error: " + r.error() + "\n";
  std::ostringstream o;
  if (r.kind() == StatementKind::Count) {
    o << r.count() << "\n";
    if (!r.note().empty() && r.count() == 0) o << "note: " << r.note() << "\n";
    return o.str();
  }
  if (!r.text().empty()) o << r.text();
  if (r.kind() == StatementKind::Show) return o.str() + (r.note().empty() ? "" : "note: " + r.note() + "\n");
  std::size_t w_id = 2, w_ext = 11, w_label = 5;
  bool existence = false;  // the column appears when some row has a P(exists)
  for (const Row& row : r.rows()) {
    existence = existence || row.existence.has_value();
    w_id = std::max(w_id, std::to_string(row.id).size());
    w_ext = std::max(w_ext, row.external_id.size());
    w_label = std::max(w_label, row.label.size());
  }
  if (!r.rows().empty()) {
    o << std::left << std::setw(static_cast<int>(w_id)) << "id" << "  " << std::setw(static_cast<int>(w_ext))
      << "external_id" << "  " << std::setw(static_cast<int>(w_label)) << "label" << "  " << std::setw(7) << "role"
      << "  " << std::setw(20) << "centroid" << "  " << std::setw(5) << "conf" << "  "
      << (existence ? "exist  " : "") << "path\n";
    for (const Row& row : r.rows()) {
      o << std::left << std::setw(static_cast<int>(w_id)) << row.id << "  " << std::setw(static_cast<int>(w_ext))
        << (row.external_id.empty() ? "-" : row.external_id) << "  " << std::setw(static_cast<int>(w_label))
        << row.label << "  " << std::setw(7) << row.role << "  " << std::setw(20)
        << (fixed(row.centroid.x()) + " " + fixed(row.centroid.y()) + " " + fixed(row.centroid.z())) << "  "
        << fixed(row.confidence, 3) << "  "
        << (!existence ? "" : row.existence ? fixed(*row.existence, 3) + "  " : std::string("-      "))
        << path_text(row, false) << (row.view_dependent ? "  (reference view)" : "")
        << (row.tentative ? "  (tentative)" : "") << "\n";
    }
  }
  o << "(" << r.total_rows() << (r.total_rows() == 1 ? " row" : " rows") << ")\n";
  if (!r.note().empty()) o << "note: " << r.note() << "\n";
  return o.str();
}

std::string format_json(const Result& r) {
  nlohmann::json j;
  if (!r.ok()) {
    j["error"] = r.error();
    return j.dump(2) + "\n";
  }
  j["scene"] = r.scene();
  j["kind"] = kind_name(r.kind());
  j["rows"] = nlohmann::json::array();
  for (const Row& row : r.rows()) {
    nlohmann::json path = nlohmann::json::array();
    for (const PathStep& s : row.path) {
      nlohmann::json step = {{"id", s.id}, {"external_id", s.external_id}, {"label", s.label}, {"role", s.role},
                             {"term", s.term}};
      if (s.posterior) step["edge"] = {{"posterior", *s.posterior}, {"kind", s.edge_kind}, {"arrow", s.arrow}};
      path.push_back(step);
    }
    j["rows"].push_back({{"id", row.id},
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
                         {"path", path}});
  }
  j["count"] = r.total_rows();
  j["note"] = r.note().empty() ? nlohmann::json(nullptr) : nlohmann::json(r.note());
  if (!r.text().empty()) j["text"] = r.text();
  return j.dump(2) + "\n";
}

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
      if (row.path.size() > 1) o << " path: " << path_text(row, true);
      o << "\n";
    }
    if (r.rows().empty()) o << "(no rows)\n";
  }
  if (!r.note().empty()) o << "note: " << r.note() << "\n";
  return o.str();
}

}  // namespace fsg::ql
