// Spatial look-ups, bulk insert and statistics on the server.
//
// Look-ups: GiST indexes on cube values (or PostGIS geometries:
// pg_spatial_index.h; led by scene_id) find candidates; the
// answer is decided in C++ on the stored doubles exactly as the SQLite
// backend decides it (boxes_overlap; distances as CentroidIndex computes them,
// sorted by distance then id), so both backends return the same ids in the
// same order, ties included.
#include "storage/internal/bulk_order.h"
#include "storage/internal/obb_codec.h"
#include "storage/internal/point_codec.h"
#include "storage/internal/store_impl.h"
#include "storage/postgres/pg_backend.h"
#include "storage/postgres/pg_rows.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsg {
namespace {

using K = StoreError::Kind;
using pg::Params;

bool by_distance_then_id(const Neighbor& a, const Neighbor& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
}

Params point_params(SceneId scene, const Eigen::Vector3d& p) {
  Params out;
  out.add(scene).add(p.x()).add(p.y()).add(p.z());
  return out;
}

void append_int(std::string& out, std::int64_t v) { out += std::to_string(v); }

// One nodes row in COPY's text format, columns as kBulkColumns.
void append_node_row(std::string& out, NodeId id, const Node& n) {
  append_int(out, id);
  out += '\t';
  append_int(out, n.scene_id);
  out += '\t';
  pg::append_copy_text(out, n.external_id);
  out += '\t';
  append_int(out, static_cast<int>(n.role));
  out += '\t';
  pg::append_copy_text(out, n.label);
  out += '\t';
  pg::append_copy_real(out, n.score);
  const auto reals = [&](const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) {
      out += '\t';
      pg::append_copy_real(out, v[k]);
    }
  };
  reals(n.centroid);
  reals(n.box.min);
  reals(n.box.max);
  out += '\t';
  if (n.oriented_box) {
    const std::array<double, 10> v = obb_codec::encode(*n.oriented_box);
    pg::append_copy_blob(out, reinterpret_cast<const std::uint8_t*>(v.data()), obb_codec::kBytes);
  } else {
    out += "\\N";
  }
  for (std::int64_t v : {n.point_count, n.observation_count, n.first_frame, n.last_frame,
                         static_cast<std::int64_t>(n.status)}) {
    out += '\t';
    append_int(out, v);
  }
  out += '\t';
  if (n.existence)
    pg::append_copy_real(out, *n.existence);
  else
    out += "\\N";
  out += '\t';
  out += n.tentative ? '1' : '0';
  out += '\n';
}

constexpr const char* kBulkColumns =
    "id, scene_id, external_id, role, label, score, cx, cy, cz, min_x, min_y, min_z, max_x, max_y, max_z, "
    "obb, point_count, observation_count, first_frame, last_frame, status, existence, tentative";

}  // namespace

std::vector<NodeId> PgBackend::nodes_overlapping(SceneId scene, const Box3& box) const {
  if (box.is_empty() || !box.min.allFinite() || !box.max.allFinite()) return {};
  return guarded([&] {
    // cube holds the doubles themselves: the GiST answer is already exact;
    // the test below keeps the decision in one place for both backends. The
    // cube's first coordinate is the scene id, so the index alone selects the
    // scene; `scene_id + 0` keeps the planner from also scanning the scene's
    // btree (a bitmap of every node of the scene: 10 ms at 10^5 nodes before
    // the table is analysed) while staying the exact filter.
    Params p;
    p.add(scene);
    for (int k = 0; k < 3; ++k) p.add(box.min[k]);
    for (int k = 0; k < 3; ++k) p.add(box.max[k]);
    // PostGIS's n-D boxes are float32 rounded outwards: a superset, decided below.
    const pg::Result r = db_->query(
        postgis_ ? "SELECT id, min_x, min_y, min_z, max_x, max_y, max_z FROM nodes WHERE scene_id + 0 = $1 AND "
                   "box_nd &&& ST_MakeLine(ST_MakePoint($2::float8, $3::float8, $4::float8, $1::float8), "
                   "ST_MakePoint($5::float8, $6::float8, $7::float8, $1::float8)) ORDER BY id"
                 : "SELECT id, min_x, min_y, min_z, max_x, max_y, max_z FROM nodes WHERE scene_id + 0 = $1 AND box && "
                   "cube(ARRAY[$1::float8, $2::float8, $3::float8, $4::float8], ARRAY[$1::float8, $5::float8, "
                   "$6::float8, $7::float8]) ORDER BY id",
        p);
    std::vector<NodeId> out;
    for (int i = 0; i < r.rows(); ++i) {
      const Box3 b{{r.real(i, 1), r.real(i, 2), r.real(i, 3)}, {r.real(i, 4), r.real(i, 5), r.real(i, 6)}};
      if (boxes_overlap(b, box)) out.push_back(r.int64(i, 0));
    }
    return out;
  });
}

std::vector<Neighbor> PgBackend::within_exact(SceneId scene, const Eigen::Vector3d& p, double radius) const {
  // A cube around the sphere, a little wider than the radius (the server
  // rounds p +- r), then the exact test of CentroidIndex::within.
  const double reach = radius * (1.0 + 1e-9) + std::numeric_limits<double>::min();
  Params q = point_params(scene, p);
  q.add(reach);
  const pg::Result r = db_->query(
      postgis_ ? "SELECT id, cx, cy, cz FROM nodes WHERE scene_id + 0 = $1 AND centroid_nd &&& ST_MakeLine("
                 "ST_MakePoint($2::float8 - $5::float8, $3::float8 - $5::float8, $4::float8 - $5::float8, "
                 "$1::float8 * 1e9::float8), ST_MakePoint($2::float8 + $5::float8, $3::float8 + $5::float8, "
                 "$4::float8 + $5::float8, $1::float8 * 1e9::float8))"
               : "SELECT id, cx, cy, cz FROM nodes WHERE scene_id + 0 = $1 AND centroid && "
                 "cube_enlarge(cube(ARRAY[$1::float8 * 1e9::float8, $2::float8, $3::float8, $4::float8]), "
                 "$5::float8, 4)",
      q);
  std::vector<Neighbor> out;
  for (int i = 0; i < r.rows(); ++i) {
    const Eigen::Vector3d c(r.real(i, 1), r.real(i, 2), r.real(i, 3));
    const double d = (c - p).norm();
    if (d <= radius) out.push_back({r.int64(i, 0), d});
  }
  std::sort(out.begin(), out.end(), by_distance_then_id);
  return out;
}

std::vector<Neighbor> PgBackend::nodes_within(SceneId scene, const Eigen::Vector3d& p, double radius) const {
  if (!(radius >= 0.0) || !p.allFinite()) return {};
  return guarded([&] {
    if (std::isinf(radius)) {
      // Everything: no cube can be that wide; the same exact test on every centroid.
      const pg::Result r = db_->query("SELECT id, cx, cy, cz FROM nodes WHERE scene_id = $1", Params().add(scene));
      std::vector<Neighbor> out;
      for (int i = 0; i < r.rows(); ++i)
        out.push_back({r.int64(i, 0), (Eigen::Vector3d(r.real(i, 1), r.real(i, 2), r.real(i, 3)) - p).norm()});
      std::sort(out.begin(), out.end(), by_distance_then_id);
      return out;
    }
    return within_exact(scene, p, radius);
  });
}

std::vector<Neighbor> PgBackend::nearest_nodes(SceneId scene, const Eigen::Vector3d& p, std::size_t k) const {
  if (k == 0 || !p.allFinite()) return {};
  return guarded([&]() -> std::vector<Neighbor> {
    // One statement: the GiST index's k nearest by the server's distance
    // bound the k-th distance (any k rows do: PostGIS's <<->> orders by
    // float32 boxes); every centroid at most that far (a little farther: the
    // server's sqrt may differ from ours in the last bit) comes back, and the
    // answer is decided here on our distance, sorted by (distance, id), so
    // ties at the k-th distance go by id as on SQLite.
    Params q = point_params(scene, p);
    q.add(static_cast<std::int64_t>(std::min<std::size_t>(k, std::numeric_limits<std::int64_t>::max())));
    constexpr const char* kReach =
        "SELECT max(sqrt(($2::float8 - cx) * ($2::float8 - cx) + ($3::float8 - cy) * ($3::float8 - cy) + "
        "($4::float8 - cz) * ($4::float8 - cz))) * (1 + 1e-9) + 1e-300 AS r FROM ";
    const std::string sql =
        postgis_ ? std::string("SELECT id, cx, cy, cz FROM nodes WHERE scene_id + 0 = $1 AND centroid_nd &&& (SELECT "
                               "ST_MakeLine(ST_MakePoint($2::float8 - r, $3::float8 - r, $4::float8 - r, "
                               "$1::float8 * 1e9::float8), ST_MakePoint($2::float8 + r, $3::float8 + r, $4::float8 + "
                               "r, $1::float8 * 1e9::float8)) FROM (") +
                       kReach +
                       "(SELECT cx, cy, cz FROM nodes WHERE scene_id + 0 = $1 ORDER BY centroid_nd <<->> "
                       "ST_MakePoint($2::float8, $3::float8, $4::float8, $1::float8 * 1e9::float8) LIMIT $5) k) m)"
                 : std::string("SELECT id, cx, cy, cz FROM nodes WHERE scene_id + 0 = $1 AND centroid && "
                               "cube_enlarge(cube(ARRAY[$1::float8 * 1e9::float8, $2::float8, $3::float8, "
                               "$4::float8]), (") +
                       kReach +
                       "(SELECT cx, cy, cz FROM nodes WHERE scene_id + 0 = $1 ORDER BY centroid <-> "
                       "cube(ARRAY[$1::float8 * 1e9::float8, $2::float8, $3::float8, $4::float8]) LIMIT $5) k), 4)";
    const pg::Result r = db_->query(sql, q);
    std::vector<Neighbor> out;
    for (int i = 0; i < r.rows(); ++i)
      out.push_back({r.int64(i, 0), (Eigen::Vector3d(r.real(i, 1), r.real(i, 2), r.real(i, 3)) - p).norm()});
    std::sort(out.begin(), out.end(), by_distance_then_id);
    if (out.size() > k) out.resize(k);
    return out;
  });
}

// When the planner's statistics call `nodes` (nearly) empty, e.g. after a
// VACUUM of a table whose rows were all deleted, it may check each foreign key
// of the geometry rows that follow through the (scene_id, id) index instead of
// the primary key: a scan of the whole index per row, quadratic in the batch
// (measured: one batch of 10^5 stalled for 15 minutes). ANALYZE inside the
// transaction counts its own new rows and replans. Only the table's owner may
// ANALYZE (a writer's bulk insert leaves it to autovacuum).
void PgBackend::refresh_statistics_after_bulk(std::size_t inserted) const {
  if (inserted < 1000) return;
  const pg::Result r =
      db_->exec("SELECT reltuples, pg_has_role(relowner, 'USAGE') FROM pg_class WHERE oid = 'nodes'::regclass");
  if (r.real(0, 0) < static_cast<double>(inserted) && r.text(0, 1) == "t") db_->exec("ANALYZE nodes");
}

std::vector<NodeId> PgBackend::add_nodes(const std::vector<Node>& nodes, const std::vector<PointCloud>& points) {
  if (!points.empty() && points.size() != nodes.size())
    throw StoreError(K::Invalid, "add_nodes: " + std::to_string(points.size()) + " point clouds for " +
                                     std::to_string(nodes.size()) + " nodes");
  for (const Node& n : nodes) validate_node(n);
  bulk::refuse_duplicate_external_ids(nodes);
  std::vector<NodeId> ids(nodes.size(), kNoNode);
  if (nodes.empty()) return ids;
  return guarded([&] {
    nested_begin("add_nodes");
    try {
      // Ids from the sequence, handed out in spatial order (one writer: consecutive).
      const pg::Result reserved = db_->query("SELECT nextval('nodes_id_seq') FROM generate_series(1, $1::bigint)",
                                             Params().add(static_cast<std::int64_t>(nodes.size())));
      const std::vector<std::size_t> order = bulk::spatial_order(nodes);
      std::string rows, geometry;
      std::vector<std::uint8_t> blob;
      for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        const NodeId id = reserved.int64(static_cast<int>(k), 0);
        ids[i] = id;
        append_node_row(rows, id, nodes[i]);
        if (!points.empty() && !points[i].xyz.empty()) {
          point_codec::encode_into(points[i], blob);
          append_int(geometry, id);
          geometry += '\t';
          append_int(geometry, static_cast<std::int64_t>(points[i].xyz.size()));
          geometry += '\t';
          pg::append_copy_blob(geometry, blob.data(), blob.size());
          geometry += '\n';
        }
      }
      db_->copy_in(std::string("COPY nodes(") + kBulkColumns + ") FROM STDIN", rows);
      refresh_statistics_after_bulk(nodes.size());
      if (!geometry.empty()) db_->copy_in("COPY node_geometry(node_id, point_count, points) FROM STDIN", geometry);
      nested_commit("add_nodes");
    } catch (...) {
      nested_abort("add_nodes");
      throw;
    }
    return ids;
  });
}

StoreStats PgBackend::stats(std::optional<SceneId> only) const {
  return guarded([&] {
    const std::unique_ptr<BackendTransaction> snapshot = begin_read();
    StoreStats out;
    out.schema_version = version_;
    for (const Scene& sc : scenes()) {
      if (only && *only != sc.id) continue;
      SceneStats s;
      s.scene_id = sc.id;
      s.name = sc.name;
      const pg::Result roles = db_->query(
          "SELECT role, count(*), min(min_x), min(min_y), min(min_z), max(max_x), max(max_y), max(max_z) "
          "FROM nodes WHERE scene_id = $1 GROUP BY role",
          Params().add(sc.id));
      for (int i = 0; i < roles.rows(); ++i) {
        const std::int64_t n = roles.int64(i, 1);
        s.nodes += n;
        const std::int64_t role = roles.int64(i, 0);
        (role == 0 ? s.objects : role == 1 ? s.carriers : s.units) += n;
        s.bounds.extend(Box3{{roles.real(i, 2), roles.real(i, 3), roles.real(i, 4)},
                             {roles.real(i, 5), roles.real(i, 6), roles.real(i, 7)}});
      }
      const pg::Result edges = db_->query(
          "SELECT kind, status, count(*) FROM edges WHERE scene_id = $1 GROUP BY kind, status", Params().add(sc.id));
      for (int i = 0; i < edges.rows(); ++i) {
        const std::int64_t n = edges.int64(i, 2);
        s.edges += n;
        (edges.int64(i, 0) == 0 ? s.part_edges : s.remote_edges) += n;
        if (edges.int64(i, 1) == 1) s.confirmed_edges += n;
      }
      const auto count = [&](const char* sql) { return db_->query(sql, Params().add(sc.id)).int64(0, 0); };
      s.candidates =
          count("SELECT count(*) FROM candidates c JOIN nodes n ON n.id = c.child_id WHERE n.scene_id = $1");
      s.observations =
          count("SELECT count(*) FROM observations o JOIN nodes n ON n.id = o.node_id WHERE n.scene_id = $1");
      s.points = count(
          "SELECT coalesce(sum(g.point_count), 0)::bigint FROM node_geometry g JOIN nodes n ON n.id = g.node_id "
          "WHERE n.scene_id = $1");
      out.scenes.push_back(s);
    }
    return out;
  });
}

}  // namespace fsg
