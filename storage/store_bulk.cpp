// Bulk insert of nodes with their points (Store::add_nodes): what makes it
// run at SQLite's own speed (docs/storage.md, "Bulk insert"):
//  - one row per node with its points in it (schema version 5: no second
//    table, no second statement and foreign-key check per node);
//  - one INSERT ... SELECT for the whole batch, its rows read from the
//    caller's memory (fsg_bulk_rows, storage/internal/bulk_rows.h): no
//    per-row binding, and one statement journal for the batch;
//  - one transaction (or a savepoint in the caller's) for the whole batch;
//  - rows in Morton order of their box centres: the ids follow space, so the
//    R*Tree grows along space and touches few pages per insert, and the nodes
//    table is appended in id order;
//  - for a large batch the nodes_box_insert trigger is dropped and the R*Tree
//    filled in one pass after the rows, as raw SQLite's bulk load does: its
//    pages then stay in the page cache instead of being pushed out (and
//    spilled to the WAL again and again) by the rows written between them.
//    The pass reads the boxes from the batch in memory (fsg_bulk_rows again),
//    not from the rows just written, whose first pages a 10^5 batch has
//    already pushed out of the cache;
//  - into an empty store, the external-id index is dropped and built once
//    after the rows (a sort instead of a B-tree insert per row).
#include "storage/internal/bulk_order.h"
#include "storage/internal/bulk_rows.h"
#include "storage/internal/store_impl.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <set>
#include <utility>

namespace fsg {
namespace {

using K = StoreError::Kind;

// From this many rows on, the per-row index and trigger work is deferred to
// one pass after the rows (below it, the schema changes cost more than they save).
constexpr std::size_t kBulkRows = 1000;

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

// A node naming a scene that does not exist is refused before any write,
// naming the node (the foreign key would refuse the whole statement too, but
// only as "FOREIGN KEY constraint failed"). One look-up per scene in the batch.
void refuse_missing_scenes(sql::Database& db, const std::vector<Node>& nodes) {
  std::set<SceneId> present;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const SceneId scene = nodes[i].scene_id;
    if (present.count(scene)) continue;
    if (!db.cached("SELECT 1 FROM scenes WHERE id = ?").bind(1, scene).step())
      throw StoreError(K::Invalid, "add_nodes: node " + std::to_string(i + 1) + " of the batch ('" + nodes[i].label +
                                       "') names scene " + std::to_string(scene) + ", which does not exist");
    present.insert(scene);
  }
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
      refuse_missing_scenes(db, nodes);
      const std::int64_t first_id = db.query_int64("SELECT ifnull(max(id), 0) + 1 FROM nodes");
      const bool large = nodes.size() >= kBulkRows;
      // Their CREATE statements, while they are dropped.
      const std::string external_index =
          first_id == 1 && large ? drop_schema_object(db, "index", "nodes_by_external_id") : std::string();
      const std::string box_trigger = large ? drop_schema_object(db, "trigger", "nodes_box_insert") : std::string();
      {
        // The whole batch in one statement, its rows read from memory through
        // fsg_bulk_rows (storage/internal/bulk_rows.h): one statement journal
        // for the batch instead of one per few rows, each copying the pages
        // those rows changed.
        const std::vector<std::size_t> order = bulk::spatial_order(nodes);
        if (!impl_->bulk_rows) impl_->bulk_rows = bulk_rows::register_module(db.handle());
        const bulk_rows::Batch batch{&nodes, &points, &order, first_id};
        const bulk_rows::Showing showing(*impl_->bulk_rows, batch);
        db.prepare(insert_nodes_from_bulk_rows_sql()).run();
        for (std::size_t k = 0; k < order.size(); ++k) ids[order[k]] = first_id + static_cast<std::int64_t>(k);
        if (!box_trigger.empty()) {
          // The R*Tree rows the trigger would have written, in one pass in id
          // (= Morton) order, from the same batch in memory: the same values
          // the rows hold, without reading back pages the rows pushed out of
          // the page cache (a 10^5 batch is larger than the cache).
          db.prepare("INSERT INTO node_boxes SELECT id, min_x, max_x, min_y, max_y, min_z, max_z, scene_id "
                     "FROM fsg_bulk_rows").run();
          db.exec(box_trigger);
        }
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
