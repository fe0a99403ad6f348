// Importer for the seed paper's reference map (HHOpenFunGraph): a map folder
// with map_nodes.json + map_nodes.npz (`save_map`) and the graph stages of its
// functional graph step, final_hierarchical_graph.json (and
// remote_relation_graph.json). docs/interchange.md maps every field.
#pragma once

#include "engine/graph.h"

#include <string>
#include <utility>
#include <vector>

namespace fsg {

// Reads the map folder into one scene (named after the folder, or its parent
// when the folder is called "map"): the final graph's nodes with their points,
// colours, boxes and roles, its O-C / C-U / O-U edges as part edges and its
// remote edges. Throws FormatError naming the file and the field.
SceneGraph read_hhofg_map(const std::string& map_dir);

// The map's CLIP semantic features as label embeddings: per top label of the
// final graph's nodes, the mean of their unit-length features (empty when the
// archive has none). The form LabelEmbeddings::from_pairs takes.
std::vector<std::pair<std::string, std::vector<float>>> read_hhofg_label_embeddings(const std::string& map_dir);

// Is `path` a reference map folder (it holds map_nodes.json)?
bool is_hhofg_map(const std::string& path);

}  // namespace fsg
