// Row <-> struct helpers of the PostgreSQL backend (pg_rows.cpp): the column
// lists and the readers, in the SQLite backend's column orders.
#pragma once

#include "storage/postgres/pg_connection.h"
#include "storage/store.h"

namespace fsg::pg_rows {

extern const char* const kSceneColumns;
Scene scene(const pg::Result& r, int row);
void bind_scene(pg::Params& p, const Scene& s);  // $1..$11

extern const char* const kNodeColumns;
Node node(const pg::Result& r, int row);
void bind_node(pg::Params& p, const Node& n);  // $1..$22 (no id)

extern const char* const kEdgeColumns;
Edge edge(const pg::Result& r, int row);

extern const char* const kCandidateColumns;
Candidate candidate(const pg::Result& r, int row);
extern const char* const kSnapshotColumns;
CandidateSnapshot snapshot(const pg::Result& r, int row);
extern const char* const kObservationColumns;
Observation observation(const pg::Result& r, int row);

inline void add_parent(pg::Params& p, NodeId parent) {
  if (parent == kNoNode)
    p.add_null();
  else
    p.add(parent);
}

}  // namespace fsg::pg_rows
