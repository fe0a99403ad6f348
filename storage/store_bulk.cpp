// Bulk insert of nodes with their points (Store::add_nodes): what makes it
// run at SQLite's own speed (docs/storage.md, "Bulk insert"):
//  - one row per node with its points in it (schema version 5: no second
//    table, no second statement and foreign-key check per node);
//  - 32 rows per INSERT statement, prepared once per call and rebound per row, text and
//    blobs bound without SQLite's copy, every blob encoded into one buffer;
//  - one transaction (or a savepoint in the caller's) for the whole batch;
//  - rows in Morton order of their box centres: the ids follow space, so the
//    R*Tree grows along space and touches few pages per insert, and the nodes
//    table is appended in id order;
//  - for a large batch the nodes_box_insert trigger is dropped and the R*Tree
//    filled in one pass after the rows, as raw SQLite's bulk load does: its
//    pages then stay in the page cache instead of being pushed out (and
//    spilled to the WAL again and again) by the rows written between them;
//  - into an empty store, the external-id index is dropped and built once
//    after the rows (a sort instead of a B-tree insert per row).
#include "storage/internal/bulk_order.h"
#include "storage/internal/point_codec.h"
#include "storage/internal/store_impl.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

namespace fsg {
namespace {

using K = StoreError::Kind;

// From this many rows on, the per-row index and trigger work is deferred to
// one pass after the rows (below it, the schema changes cost more than they save).
constexpr std::size_t kBulkRows = 1000;

// Rows per INSERT statement: 32 x 25 parameters stay under 999, the smallest
// limit an SQLite build may have (SQLITE_MAX_VARIABLE_NUMBER).
constexpr std::size_t kRowsPerInsert = 32;

// Drops the named index or trigger and returns the statement that creates it
// again ("" when there is none). Inside the batch's transaction: no other
// connection ever sees it missing, and a rollback restores it.
std::string drop_schema_object(sql::Database& db, const char* type, const char* name) {
  sql::Statement q = db.prepare("SELECT sql FROM sqlite_master WHERE type = ? AND name = ?");
  q.bind(1, std::string_view(type)).bind(2, std::string_view(name));
  std::string create;
  if (q.step()) create = q.column_text(0);
  q.reset();
  if (!create.empty()) db.exec(std::string("DROP ") + type + " " + name);
  return create;
}

}  // namespace

std::vector<NodeId> SqliteBackend::add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points) {
  if (!points.empty() && points.size() != nodes.size())
    throw StoreError(K::Invalid, "add_nodes: " + std::to_string(points.size()) + " point clouds for " +
                                     std::to_string(nodes.size()) + " nodes");
  for (const Node& n : nodes) validate_node(n);
  bulk::refuse_duplicate_external_ids(nodes);
  std::vector<NodeId> ids(nodes.size(), kNoNode);
  if (nodes.empty()) return ids;
  return guarded(*impl_, [&] {
    sql::Database& db = impl_->db;
    // Our own transaction when none is open, else a savepoint in the caller's.
    const bool own = sqlite3_get_autocommit(db.handle()) != 0;
    std::optional<sql::Transaction> tx;
    if (own)
      tx.emplace(db);
    else
      db.exec("SAVEPOINT add_nodes");
    try {
      const std::int64_t first_id = db.query_int64("SELECT ifnull(max(id), 0) + 1 FROM nodes");
      const bool large = nodes.size() >= kBulkRows;
      // Their CREATE statements, while they are dropped.
      const std::string external_index =
          first_id == 1 && large ? drop_schema_object(db, "index", "nodes_by_external_id") : std::string();
      const std::string box_trigger = large ? drop_schema_object(db, "trigger", "nodes_box_insert") : std::string();
      {
        // One row per node, its points in it (schema version 5), kRowsPerInsert
        // rows per statement: a statement's step opens and closes a cursor on
        // the table, each index and the scenes table (the foreign key), and
        // raw SQLite's INSERT ... SELECT does that once for all its rows.
        const std::vector<std::size_t> order = bulk::spatial_order(nodes);
        const std::size_t full = order.size() / kRowsPerInsert * kRowsPerInsert;
        std::optional<sql::Statement> many, tail;
        if (full > 0) many.emplace(db.prepare(insert_nodes_with_geometry_sql(kRowsPerInsert)));
        if (full < order.size()) tail.emplace(db.prepare(insert_nodes_with_geometry_sql(order.size() - full)));
        // Every row's blob stays bound (without a copy) until its statement has run.
        std::vector<std::uint8_t> blobs;
        std::vector<std::size_t> ends;
        for (std::size_t start = 0; start < order.size(); start += kRowsPerInsert) {
          sql::Statement& ins = start < full ? *many : *tail;
          const std::size_t rows = std::min(kRowsPerInsert, order.size() - start);
          blobs.clear();
          ends.clear();
          for (std::size_t r = 0; r < rows; ++r) {
            const std::size_t i = order[start + r];
            if (!points.empty() && !points[i].xyz.empty()) point_codec::append_to(points[i], blobs);
            ends.push_back(blobs.size());
          }
          for (std::size_t r = 0; r < rows; ++r) {
            const std::size_t k = start + r, i = order[k];
            const int base = static_cast<int>(r) * kNodeWithGeometryParams;
            const NodeId id = first_id + static_cast<std::int64_t>(k);
            bind_node_fields(ins, nodes[i], false, base);
            ins.bind(base + 23, id);
            const std::size_t begin = r ? ends[r - 1] : 0;
            if (ends[r] > begin) {
              ins.bind_blob_static(base + 24, blobs.data() + begin, ends[r] - begin);
              ins.bind(base + 25, static_cast<std::int64_t>(points[i].xyz.size()));
            } else {
              ins.bind_null(base + 24).bind(base + 25, std::int64_t{0});
            }
            ids[i] = id;
          }
          ins.run();
        }
      }
      if (!box_trigger.empty()) {
        // The R*Tree rows the trigger would have written, in one pass over
        // the new rows in id (= Morton) order.
        sql::Statement fill = db.prepare(
            "INSERT INTO node_boxes SELECT id, min_x, max_x, min_y, max_y, min_z, max_z, scene_id FROM nodes "
            "WHERE id >= ? ORDER BY id");
        fill.bind(1, first_id).run();
        db.exec(box_trigger);
      }
      if (!external_index.empty()) db.exec(external_index);
      if (own)
        tx->commit();
      else
        db.exec("RELEASE add_nodes");
    } catch (...) {
      if (!own) {
        db.exec("ROLLBACK TO add_nodes");
        db.exec("RELEASE add_nodes");
      }
      throw;  // our own transaction rolls back as it goes out of scope
    }
    impl_->touched();
    return ids;
  });
}

}  // namespace fsg
