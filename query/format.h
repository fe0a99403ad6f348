// Printing results: the CLI/REPL table, the --json document, and the compact
// one-line-per-row form the golden tests compare against.
#pragma once

#include "fsg/query.h"
#include "query/text_table.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace fsg::ql {

// The rows of a result as text cells, one column per row field (result_columns
// in format.cpp is the one list of them). `all_fields`: every field (CSV, TSV);
// else the columns the aligned table shows (no boxes, score, view flag).
// Counts are one "count" cell. Vectors are "x,y,z" (no spaces: whitespace-cuttable).
TextTable result_table(const Result& r, bool all_fields);

// A result in any output mode. Table, Box and Markdown are for people: the text
// of explain/show/path, "(N rows)" and the note come with them. Csv and Tsv hold
// the cells only (the caller shows the note elsewhere); Json is format_json.
// `max_width` fits Table and Box output into that many columns (0: no limit;
// fit_to_width in text_table.h): the CLI passes the terminal's width.
std::string format_result(const Result& r, OutputMode mode, bool headers = true, std::size_t max_width = 0);
// {"scene" (null for `in all scenes`), "all_scenes", "kind", "rows": [{scene, scene_id, id, external_id, label, role, centroid, box_min,
// box_max, score, confidence, view_dependent, approach: {front, right, up,
// source}, [oriented_box in the world frame,] path: [{..., edge: {posterior,
// kind, arrow, relation}}]}], "frame", "count", "note", "suggestions": [{term,
// labels}], "text"}
std::string format_json(const Result& r);
// The same document as a JSON value (format_json prints it), for servers that add fields.
nlohmann::json result_json(const Result& r);
// Golden form: "EXT label [role] conf=0.680 path: EXT <-0.85 EXT ..." per row
// ("SCENE: EXT ..." for `in all scenes`).
std::string format_compact(const Result& r);

// A path for people: each node's label and store id, then the edge to the next
// (arrow, [remote], posterior, relation text): `knob #16 <-0.80 "rotate to
// adjust the setting" control panel #15`. The table's path column and the text
// of `path NODE`; CSV, TSV and JSON keep the full ids. Without `relations`:
// `knob #16 <-0.80 control panel #15` (a narrow terminal's table).
std::string readable_path(const std::vector<PathStep>& steps, bool relations = true);

// "ext-id" when present (UUIDs, 32+ characters, cut to 8 in compact form), else "#id".
std::string node_name(std::int64_t id, const std::string& external_id, bool shorten);

}  // namespace fsg::ql
