// What both backends' bulk inserts share (storage/store_bulk.cpp,
// storage/postgres/pg_spatial.cpp): the spatial order rows go in, so a bulk
// insert gives the same ids on either, and the refusal of repeated external ids.
#pragma once

#include "engine/graph.h"

#include <cstddef>
#include <vector>

namespace fsg::bulk {

// Input positions in Morton (Z-order) order of the box centres over the
// batch's bounds; ties keep input order.
std::vector<std::size_t> spatial_order(const std::vector<Node>& nodes);

// Two nodes of one scene with one non-empty external id: refused (StoreError
// Invalid) before any write, as the unique index would refuse the second.
void refuse_duplicate_external_ids(const std::vector<Node>& nodes);

}  // namespace fsg::bulk
