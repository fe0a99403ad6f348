// Bulk insert of nodes with their points (Store::add_nodes): what makes it
// run at SQLite's own speed (docs/storage.md, "Bulk insert"):
//  - two statements prepared once per call and rebound per row, text and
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

// Spreads the low 21 bits of v to every third bit.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// Input positions in Morton (Z-order) order of the box centres over the
// batch's bounds; ties keep input order.
std::vector<std::size_t> spatial_order(const std::vector<Node>& nodes) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Node& n : nodes) {
    lo = lo.cwiseMin(n.box.center());
    hi = hi.cwiseMax(n.box.center());
  }
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(1e-12));
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector3d u = (nodes[i].box.center() - lo).cwiseQuotient(extent) * 2097151.0;
    keyed[i] = {spread3(static_cast<std::uint64_t>(u.x())) | spread3(static_cast<std::uint64_t>(u.y())) << 1 |
                    spread3(static_cast<std::uint64_t>(u.z())) << 2,
                i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = keyed[i].second;
  return order;
}

// Two nodes of one scene with one non-empty external id: refused before any
// write, as the unique index would refuse the second.
void refuse_duplicate_external_ids(const std::vector<Node>& nodes) {
  std::vector<std::pair<SceneId, const std::string*>> ids;
  for (const Node& n : nodes)
    if (!n.external_id.empty()) ids.emplace_back(n.scene_id, &n.external_id);
  std::sort(ids.begin(), ids.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : *a.second < *b.second;
  });
  for (std::size_t i = 1; i < ids.size(); ++i)
    if (ids[i].first == ids[i - 1].first && *ids[i].second == *ids[i - 1].second)
      throw StoreError(K::Invalid, "two nodes of scene " + std::to_string(ids[i].first) + " have external id '" +
                                       *ids[i].second + "'");
}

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

}  // namespace

std::vector<NodeId> SqliteBackend::add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points) {
  if (!points.empty() && points.size() != nodes.size())
    throw StoreError(K::Invalid, "add_nodes: " + std::to_string(points.size()) + " point clouds for " +
                                     std::to_string(nodes.size()) + " nodes");
  for (const Node& n : nodes) validate_node(n);
  refuse_duplicate_external_ids(nodes);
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
        sql::Statement ins = db.prepare(kInsertNodeSql);
        sql::Statement geo = db.prepare("INSERT INTO node_geometry(node_id, point_count, points) VALUES (?,?,?)");
        std::vector<std::uint8_t> blob;
        const std::vector<std::size_t> order = spatial_order(nodes);
        for (std::size_t k = 0; k < order.size(); ++k) {
          const std::size_t i = order[k];
          const NodeId id = first_id + static_cast<std::int64_t>(k);
          bind_node_fields(ins, nodes[i], false);
          ins.bind(23, id);
          ins.run();
          ids[i] = id;
          if (!points.empty() && !points[i].xyz.empty()) {
            point_codec::encode_into(points[i], blob);
            geo.bind(1, id).bind(2, static_cast<std::int64_t>(points[i].xyz.size()));
            geo.bind_blob_static(3, blob.data(), blob.size());
            geo.run();
          }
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
