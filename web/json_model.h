// The graph model as the viewer's JSON: one function per struct, so a field
// added to the model (e.g. a node's existence) is added in one place.
#pragma once

#include "engine/graph.h"

#include <nlohmann/json.hpp>

namespace fsg::web {

nlohmann::json vec3_json(const Eigen::Vector3d& v);
// {id, name, up, source, reference_view: {kind, direction} | null}
nlohmann::json scene_json(const Scene& scene);
// {id, external_id, label, role, score, centroid, box: {min, max}, oriented_box | null,
//  point_count, observation_count, first_frame, last_frame, status}
nlohmann::json node_json(const Node& node);
// {id, child, parent, kind, relation, posterior, log_odds, decision, status}
nlohmann::json edge_json(const Edge& edge);
// {parent (id | null for the null parent), probability, log_odds, observations, decision}
nlohmann::json candidate_json(const Candidate& candidate);
// {frame, parent (id | null), probability, log_odds}
nlohmann::json snapshot_json(const CandidateSnapshot& snapshot);
// {frame, score, box2d: [x0, y0, x1, y1], camera_position, view_direction}
nlohmann::json observation_json(const Observation& observation);
// {object, carrier, unit}: "#rrggbb" of each role, the exports' table (engine/role_colours.h)
nlohmann::json role_colours_json();

}  // namespace fsg::web
