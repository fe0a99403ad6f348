// Store::Impl and the helpers the store_*.cpp files share.
#pragma once

#include "storage/centroid_index.h"
#include "storage/internal/sqlite.h"
#include "storage/store.h"

#include <map>
#include <memory>
#include <utility>

namespace fsg {

struct Store::Impl {
  Impl(const std::string& path, sql::Database::Mode mode) : db(path, mode) {}
  sql::Database db;
  int version{0};
  bool read_only{false};

  // k-d trees per scene, rebuilt when the scene changes: own writes bump
  // `local_writes`; other connections' commits change PRAGMA data_version.
  struct CachedIndex {
    std::int64_t data_version{-1};
    std::int64_t local_writes{-1};
    std::unique_ptr<CentroidIndex> index;
  };
  std::map<SceneId, CachedIndex> centroid_indexes;
  std::int64_t local_writes{0};
  void touched() { ++local_writes; }
  const CentroidIndex& centroid_index(SceneId scene);
};

// Converts SQLite failures into StoreErrors naming the file; keeps StoreErrors.
template <class F>
auto guarded(const Store::Impl& impl, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const StoreError&) {
    throw;
  } catch (const sql::Error& e) {
    using K = StoreError::Kind;
    K kind = e.is_corruption() ? K::Corrupt : e.is_busy() ? K::Busy : K::Io;
    const int primary = e.code() & 0xff;
    if (primary == 8 /* SQLITE_READONLY */) kind = K::ReadOnly;
    if (primary == 19 /* SQLITE_CONSTRAINT */) kind = K::Invalid;
    std::string msg = e.what();
    if (kind == K::Corrupt) msg += " (the file is corrupted; restore it from a backup)";
    throw StoreError(kind, msg);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw StoreError(StoreError::Kind::Corrupt, "database '" + impl.db.path() + "': " + e.what());
  }
}

// Node rows (store_nodes.cpp): the checks every written node passes (throws
// StoreError Invalid); binding parameters 1-22 of kInsertNodeSql (23 is the
// id) or of the update; copy_text false binds label and external id without
// SQLite's copy (the node must outlive the step).
void validate_node(const Node& n);
void bind_node_fields(sql::Statement& st, const Node& n, bool copy_text);
extern const char* const kInsertNodeSql;

// Row <-> struct helpers (store_rows.cpp).
Node read_node_row(const sql::Statement& st);  // columns in kNodeColumns order
extern const char* const kNodeColumns;
Edge read_edge_row(const sql::Statement& st);  // columns in kEdgeColumns order
extern const char* const kEdgeColumns;
std::string reference_view_to_json(const ReferenceView& view);
ReferenceView reference_view_from_json(const std::string& text);

}  // namespace fsg
