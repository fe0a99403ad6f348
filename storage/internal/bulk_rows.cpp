#include "storage/internal/bulk_rows.h"

#include "storage/internal/obb_codec.h"
#include "storage/internal/point_codec.h"
#include "storage/internal/sqlite.h"

#include <sqlite3.h>

#include <cstring>
#include <exception>
#include <new>
#include <string>

namespace fsg::bulk_rows {
namespace {

// The column numbers of the declared table below.
enum Column {
  kSceneId, kExternalId, kRole, kLabel, kScore, kCx, kCy, kCz, kMinX, kMinY, kMinZ, kMaxX, kMaxY, kMaxZ, kObb,
  kPointCount, kObservationCount, kFirstFrame, kLastFrame, kStatus, kExistence, kTentative, kId, kGeometry,
  kGeometryPoints
};

constexpr const char* kDeclaration =
    "CREATE TABLE x(scene_id, external_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, "
    "max_z, obb, point_count, observation_count, first_frame, last_frame, status, existence, tentative, id, "
    "geometry, geometry_points)";

std::size_t rows_of(const Batch* b) { return b && b->order ? b->order->size() : 0; }

// SQLite sees the bases; ours are the derived types (static_cast back).
struct Table : sqlite3_vtab {
  Slot* slot{nullptr};
};

struct Cursor : sqlite3_vtab_cursor {
  const Batch* batch{nullptr};
  std::size_t row{0};
  // The current row's node and points (none: null), looked up once per row
  // rather than once per column.
  const Node* node{nullptr};
  const PointCloud* points{nullptr};
  std::vector<std::uint8_t> blob;  // the current row's points, encoded
  void seek(std::size_t k) {
    row = k;
    if (k >= rows_of(batch)) return;
    const std::size_t i = (*batch->order)[k];
    node = &(*batch->nodes)[i];
    points = batch->points->empty() ? nullptr : &(*batch->points)[i];
  }
};

int vt_connect(sqlite3* db, void* aux, int, const char* const*, sqlite3_vtab** out, char**) {
  const int rc = sqlite3_declare_vtab(db, kDeclaration);
  if (rc != SQLITE_OK) return rc;
  Table* t = new (std::nothrow) Table{};
  if (!t) return SQLITE_NOMEM;
  t->slot = static_cast<Slot*>(aux);
  *out = t;
  return SQLITE_OK;
}

int vt_disconnect(sqlite3_vtab* t) {
  delete static_cast<Table*>(t);
  return SQLITE_OK;
}

// One plan: a scan of the batch in its order.
int vt_best_index(sqlite3_vtab* t, sqlite3_index_info* info) {
  const double rows = double(rows_of(static_cast<Table*>(t)->slot->batch));
  info->estimatedCost = rows;
  info->estimatedRows = static_cast<sqlite3_int64>(rows);
  return SQLITE_OK;
}

int vt_open(sqlite3_vtab* t, sqlite3_vtab_cursor** out) {
  Cursor* c = new (std::nothrow) Cursor{};
  if (!c) return SQLITE_NOMEM;
  c->batch = static_cast<Table*>(t)->slot->batch;
  *out = c;
  return SQLITE_OK;
}

int vt_close(sqlite3_vtab_cursor* c) {
  delete static_cast<Cursor*>(c);
  return SQLITE_OK;
}

int vt_filter(sqlite3_vtab_cursor* c, int, const char*, int, sqlite3_value**) {
  static_cast<Cursor*>(c)->seek(0);
  return SQLITE_OK;
}

int vt_next(sqlite3_vtab_cursor* c) {
  Cursor* k = static_cast<Cursor*>(c);
  k->seek(k->row + 1);
  return SQLITE_OK;
}

int vt_eof(sqlite3_vtab_cursor* c) {
  const Cursor* k = static_cast<const Cursor*>(c);
  return k->row >= rows_of(k->batch);
}

int vt_rowid(sqlite3_vtab_cursor* c, sqlite3_int64* out) {
  *out = static_cast<sqlite3_int64>(static_cast<Cursor*>(c)->row);
  return SQLITE_OK;
}

void result_text(sqlite3_context* ctx, const std::string& s) {
  // The batch's strings stay unchanged while the statement runs.
  sqlite3_result_text(ctx, s.data(), static_cast<int>(s.size()), SQLITE_STATIC);
}

// The values bind_node_fields binds for an INSERT of the node (store_nodes.cpp).
int vt_column(sqlite3_vtab_cursor* c, sqlite3_context* ctx, int col) {
  Cursor& k = *static_cast<Cursor*>(c);
  const Node& n = *k.node;
  switch (col) {
    case kSceneId: sqlite3_result_int64(ctx, n.scene_id); break;
    case kExternalId: result_text(ctx, n.external_id); break;
    case kRole: sqlite3_result_int(ctx, static_cast<int>(n.role)); break;
    case kLabel: result_text(ctx, n.label); break;
    case kScore: sqlite3_result_double(ctx, n.score); break;
    case kCx: case kCy: case kCz: sqlite3_result_double(ctx, n.centroid[col - kCx]); break;
    case kMinX: case kMinY: case kMinZ: sqlite3_result_double(ctx, n.box.min[col - kMinX]); break;
    case kMaxX: case kMaxY: case kMaxZ: sqlite3_result_double(ctx, n.box.max[col - kMaxX]); break;
    case kObb:
      if (n.oriented_box) {
        const std::array<double, 10> v = obb_codec::encode(*n.oriented_box);
        sqlite3_result_blob(ctx, v.data(), static_cast<int>(obb_codec::kBytes), SQLITE_TRANSIENT);
      } else {
        sqlite3_result_null(ctx);
      }
      break;
    case kPointCount: sqlite3_result_int64(ctx, n.point_count); break;
    case kObservationCount: sqlite3_result_int64(ctx, n.observation_count); break;
    case kFirstFrame: sqlite3_result_int64(ctx, n.first_frame); break;
    case kLastFrame: sqlite3_result_int64(ctx, n.last_frame); break;
    case kStatus: sqlite3_result_int(ctx, static_cast<int>(n.status)); break;
    case kExistence:
      if (n.existence)
        sqlite3_result_double(ctx, *n.existence);
      else
        sqlite3_result_null(ctx);
      break;
    case kTentative: sqlite3_result_int(ctx, n.tentative ? 1 : 0); break;
    case kId: sqlite3_result_int64(ctx, k.batch->first_id + static_cast<std::int64_t>(k.row)); break;
    case kGeometry: {
      const PointCloud* pc = k.points;
      if (!pc || pc->xyz.empty()) {
        sqlite3_result_null(ctx);
        break;
      }
      try {
        point_codec::encode_into(*pc, k.blob);
      } catch (const std::exception& e) {  // refused before the insert (Store::add_nodes); never through C
        sqlite3_result_error(ctx, e.what(), -1);
        break;
      }
      // Not copied: SQLite reads the value into the row it writes before it
      // asks for the next row's (or for this column again, which re-encodes
      // the same bytes into the same buffer), and the cursor owns the buffer.
      sqlite3_result_blob(ctx, k.blob.data(), static_cast<int>(k.blob.size()), SQLITE_STATIC);
      break;
    }
    case kGeometryPoints:
      sqlite3_result_int64(ctx, k.points ? static_cast<sqlite3_int64>(k.points->xyz.size()) : 0);
      break;
    default: sqlite3_result_null(ctx);
  }
  return SQLITE_OK;
}

sqlite3_module make_module() {
  sqlite3_module m;
  std::memset(&m, 0, sizeof m);
  m.iVersion = 0;
  m.xCreate = nullptr;  // eponymous only: no CREATE VIRTUAL TABLE, nothing in the schema
  m.xConnect = vt_connect;
  m.xBestIndex = vt_best_index;
  m.xDisconnect = vt_disconnect;
  m.xDestroy = vt_disconnect;
  m.xOpen = vt_open;
  m.xClose = vt_close;
  m.xFilter = vt_filter;
  m.xNext = vt_next;
  m.xEof = vt_eof;
  m.xColumn = vt_column;
  m.xRowid = vt_rowid;
  return m;
}

void free_slot(void* slot) { delete static_cast<Slot*>(slot); }

}  // namespace

Slot* register_module(sqlite3* db) {
  static const sqlite3_module module = make_module();
  Slot* slot = new Slot;
  // On failure SQLite calls free_slot itself.
  const int rc = sqlite3_create_module_v2(db, "fsg_bulk_rows", &module, slot, free_slot);
  if (rc != SQLITE_OK) throw sql::Error(rc, std::string("registering fsg_bulk_rows: ") + sqlite3_errstr(rc));
  return slot;
}

}  // namespace fsg::bulk_rows
