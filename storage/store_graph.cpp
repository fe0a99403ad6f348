// Statistics, and the nesting whole-scene writes use (store_backend.cpp).
#include "storage/internal/store_impl.h"

namespace fsg {

// write_scene_graph's nesting: SAVEPOINT nests in a caller's transaction and
// starts one of its own outside any.
void SqliteBackend::nested_begin(const char* name) {
  guarded(*impl_, [&] { impl_->db.exec(std::string("SAVEPOINT ") + name); });
}

void SqliteBackend::nested_commit(const char* name) {
  guarded(*impl_, [&] { impl_->db.exec(std::string("RELEASE ") + name); });
}

void SqliteBackend::nested_abort(const char* name) noexcept {
  // After an I/O error SQLite may have rolled the whole transaction back,
  // and this savepoint with it: the error to report is the original one,
  // not "no such savepoint".
  try {
    impl_->db.exec(std::string("ROLLBACK TO ") + name);
    impl_->db.exec(std::string("RELEASE ") + name);
  } catch (const std::exception&) {
  }
}

StoreStats SqliteBackend::stats(std::optional<SceneId> only) const {
  return guarded(*impl_, [&] {
    StoreStats out;
    out.schema_version = impl_->version;
    for (const Scene& sc : scenes()) {
      if (only && *only != sc.id) continue;
      SceneStats s;
      s.scene_id = sc.id;
      s.name = sc.name;
      sql::Statement roles = impl_->db.cached(
          "SELECT role, count(*), min(min_x), min(min_y), min(min_z), max(max_x), max(max_y), max(max_z) "
          "FROM nodes WHERE scene_id = ? GROUP BY role");
      roles.bind(1, sc.id);
      while (roles.step()) {
        const std::int64_t n = roles.column_int64(1);
        s.nodes += n;
        const std::int64_t role = roles.column_int64(0);
        (role == 0 ? s.objects : role == 1 ? s.carriers : s.units) += n;
        s.bounds.extend(Box3{{roles.column_double(2), roles.column_double(3), roles.column_double(4)},
                             {roles.column_double(5), roles.column_double(6), roles.column_double(7)}});
      }
      sql::Statement edges = impl_->db.cached(
          "SELECT kind, status, count(*) FROM edges WHERE scene_id = ? GROUP BY kind, status");
      edges.bind(1, sc.id);
      while (edges.step()) {
        const std::int64_t n = edges.column_int64(2);
        s.edges += n;
        (edges.column_int64(0) == 0 ? s.part_edges : s.remote_edges) += n;
        if (edges.column_int64(1) == 1) s.confirmed_edges += n;
      }
      auto count = [&](const char* sql) {
        sql::Statement st = impl_->db.cached(sql);
        st.bind(1, sc.id);
        return st.step() ? st.column_int64(0) : 0;
      };
      s.candidates = count("SELECT count(*) FROM candidates c JOIN nodes n ON n.id = c.child_id WHERE n.scene_id = ?");
      s.observations =
          count("SELECT count(*) FROM observations o JOIN nodes n ON n.id = o.node_id WHERE n.scene_id = ?");
      s.points = count(
          "SELECT ifnull(sum(geometry_points), 0) FROM nodes WHERE scene_id = ?");
      out.scenes.push_back(s);
    }
    return out;
  });
}

}  // namespace fsg
