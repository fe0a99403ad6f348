// fsg_bulk_rows: the rows of one Store::add_nodes call, read by SQLite
// straight from the caller's nodes and points (an eponymous virtual table on
// the store's own connection), so the whole batch goes in with one
// `INSERT INTO nodes ... SELECT ... FROM fsg_bulk_rows`, as raw SQLite's bulk
// load does (docs/storage.md, "Bulk insert").
//
// Why one statement and not many multi-row INSERTs: inside a transaction,
// SQLite gives every statement that writes several rows and may fail half-way
// (a NOT NULL, CHECK or foreign-key constraint) a statement journal, and
// copies into it each page that existed before the statement and that the
// statement changes. 32-row statements each changed the table's and the scene
// index's last pages: at 10^5 nodes that was 75 MB of sub-journal writes, as
// much as the file itself. One statement journals only the pages that existed
// before the batch.
#pragma once

#include "engine/graph.h"

#include <cstddef>
#include <cstdint>
#include <vector>

struct sqlite3;

namespace fsg::bulk_rows {

// One batch, as fsg_bulk_rows shows it: row k is nodes[order[k]] with id
// first_id + k and the points points[order[k]] (none when points is empty).
// The columns are those of a node row: scene_id, external_id, role, label,
// score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, obb,
// point_count, observation_count, first_frame, last_frame, status, existence,
// tentative, id, geometry (the point_codec blob, NULL without points),
// geometry_points.
struct Batch {
  const std::vector<Node>* nodes{nullptr};
  const std::vector<PointCloud>* points{nullptr};
  const std::vector<std::size_t>* order{nullptr};
  std::int64_t first_id{1};
};

// Where a connection's fsg_bulk_rows looks for its batch (no batch: no rows).
struct Slot {
  const Batch* batch{nullptr};
};

// Registers fsg_bulk_rows on `db` and returns its slot, owned by the
// connection (freed when it closes). Throws sql::Error on failure.
Slot* register_module(sqlite3* db);

// Shows `batch` in `slot` for its lifetime (the statement that reads it runs
// inside), then no rows again.
class Showing {
 public:
  Showing(Slot& slot, const Batch& batch) : slot_(slot) { slot_.batch = &batch; }
  ~Showing() { slot_.batch = nullptr; }
  Showing(const Showing&) = delete;
  Showing& operator=(const Showing&) = delete;

 private:
  Slot& slot_;
};

}  // namespace fsg::bulk_rows
