// `fsg import DB MAP_DIR --format hhofg` (storage/interchange/hhofg_map.h):
// a map folder written from a simulated kitchen's ground truth imports with
// its points, boxes, roles and edges, answers chain queries, scores with
// `fsg eval`, and every malformed file is refused naming the file and field.
#include "engine/labels/label_embeddings.h"
#include "engine/labels/label_similarity.h"
#include "io/npy.h"
#include "storage/interchange/hhofg_map.h"
#include "storage/interchange/graph_json.h"
#include "tests/hhofg/hhofg_fixture.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace fsg {
namespace {

namespace fs = std::filesystem;
using test::sq;

test::CommandResult fsg(const std::string& args) { return test::run_fsg_as("timeout 300 ", args); }

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

nlohmann::json gt_scene() { return nlohmann::json::parse(slurp(test::hhofg_kitchen() + "/gt.json"))["scenes"][0]; }

// The ground truth's handle <- drawer <- cabinet chains, as "handle-id drawer-id cabinet-id" of the map's node ids.
std::set<std::string> gt_chains() {
  const auto g = gt_scene();
  std::map<long long, std::set<std::string>> label;  // a label's alternatives ("cabinet / cupboard")
  std::map<long long, long long> parent;             // part edges: child -> parent
  for (const auto& n : g["nodes"]) {
    const std::string text = n["label"];
    for (std::size_t a = 0; a <= text.size();) {
      std::size_t b = text.find(" / ", a);
      if (b == std::string::npos) b = text.size();
      label[n["id"]].insert(text.substr(a, b - a));
      a = b + 3;
    }
  }
  for (const auto& e : g["edges"])
    if (e.value("kind", "part") == "part") parent[e["child"]] = e["parent"];
  auto id = [](long long k) {
    char b[16];
    std::snprintf(b, sizeof b, "node_%04lld", k);
    return std::string(b);
  };
  std::set<std::string> out;
  for (const auto& [child, p] : parent)
    if (label[child].count("handle") && label[p].count("drawer") && parent.count(p) && label[parent[p]].count("cabinet"))
      out.insert(id(child) + " " + id(p) + " " + id(parent[p]));
  return out;
}

TEST(HhofgMap, ImportsAndAnswersHandleOfDrawerOfCabinet) {
  test::TempDir dir;
  const std::string map = dir.path("run/map"), db = dir.path("m.fsg");
  test::make_hhofg("map " + sq(test::hhofg_kitchen()) + " " + sq(map));
  const test::CommandResult imp = fsg("import " + sq(db) + " " + sq(map) + " --format hhofg");
  ASSERT_EQ(imp.exit_code, 0) << imp.err;
  const auto g = gt_scene();
  // The ground truth's edges and the fixture's one remote edge (knob -> oven).
  EXPECT_EQ(imp.out, "imported scene 'run': " + std::to_string(g["nodes"].size()) + " nodes, " +
                         std::to_string(g["edges"].size() + 1) + " edges\n");
  // Detected without --format too.
  EXPECT_EQ(fsg("import " + sq(dir.path("d.fsg")) + " " + sq(map)).exit_code, 0);

  const std::set<std::string> want = gt_chains();
  ASSERT_GE(want.size(), 2u);
  const test::CommandResult q = fsg("query " + sq(db) + " 'handle <- drawer <- cabinet' --json");
  ASSERT_EQ(q.exit_code, 0) << q.err;
  const auto rows = nlohmann::json::parse(q.out);
  EXPECT_EQ(rows["count"], want.size());
  std::set<std::string> got;
  for (const auto& row : rows["rows"]) {
    std::string chain;
    for (const auto& n : row["path"]) chain += (chain.empty() ? "" : " ") + n["external_id"].get<std::string>();
    got.insert(chain);
  }
  EXPECT_EQ(got, want) << q.out.substr(0, 2000);
}

TEST(HhofgMap, PointsBoxesRolesAndEdgesRoundTrip) {
  test::TempDir dir;
  const std::string map = dir.path("map");
  test::make_hhofg("map " + sq(test::hhofg_kitchen()) + " " + sq(map) + " --string-nodes");
  const SceneGraph s = read_hhofg_map(map);
  const auto g = gt_scene();
  ASSERT_EQ(s.nodes.size(), g["nodes"].size());  // the rejected track is not a graph node
  // Against the archive itself: every node's box, centroid and points.
  const io::NpzArchive z = io::NpzArchive::open_file(map + "/map_nodes.npz");
  const io::NpyArray off = z.read("point_offsets"), pts = z.read("points_world"), lo = z.read("bbox_min"),
                     hi = z.read("bbox_max"), col = z.read("colors_rgb");
  const auto ids = nlohmann::json::parse(slurp(map + "/map_nodes.json"))["node_ids"];
  std::map<NodeId, const PointCloud*> geometry;
  for (const auto& [id, pc] : s.geometry) geometry[id] = &pc;
  std::size_t checked = 0;
  for (const Node& n : s.nodes) {
    std::size_t r = 0;
    while (ids[r] != n.external_id) ++r;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(n.box.min[k], lo.number(3 * r + k));
      EXPECT_EQ(n.box.max[k], hi.number(3 * r + k));
    }
    ASSERT_TRUE(geometry.count(n.id));
    const PointCloud& pc = *geometry[n.id];
    const auto first = static_cast<std::size_t>(off.integer(r)), last = static_cast<std::size_t>(off.integer(r + 1));
    ASSERT_EQ(pc.xyz.size(), last - first);
    EXPECT_EQ(n.point_count, static_cast<std::int64_t>(last - first));
    for (std::size_t k = first; k < last; ++k, ++checked) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(pc.xyz[k - first][c], static_cast<float>(pts.number(3 * k + c)));
        EXPECT_EQ(pc.rgb[k - first][static_cast<std::size_t>(c)], col.number(3 * k + c));
      }
    }
  }
  EXPECT_EQ(checked, 27u * s.nodes.size());
  // Roles and edges against the ground truth it was written from.
  std::map<std::string, const Node*> by_ext;
  for (const Node& n : s.nodes) by_ext[n.external_id] = &n;
  std::size_t remote = 0;
  for (const auto& e : g["edges"]) {
    char c[16], p[16];
    std::snprintf(c, sizeof c, "node_%04lld", e["child"].get<long long>());
    std::snprintf(p, sizeof p, "node_%04lld", e["parent"].get<long long>());
    const Node *cn = by_ext.at(c), *pn = by_ext.at(p);
    const auto it = std::find_if(s.edges.begin(), s.edges.end(),
                                 [&](const Edge& x) { return x.child_id == cn->id && x.parent_id == pn->id; });
    ASSERT_NE(it, s.edges.end()) << c << " -> " << p;
    EXPECT_EQ(it->relation, e.value("relation", ""));
    const bool is_remote = e.value("kind", "part") == "remote";
    remote += is_remote;
    EXPECT_EQ(it->kind, is_remote ? EdgeKind::Remote : EdgeKind::Part);
    EXPECT_EQ(it->posterior, is_remote ? 0.8 : cn->role == Role::Unit && pn->role == Role::Carrier ? 0.85 : 0.9);
  }
  // Remote edges of both stages counted once: the ground truth's and the fixture's knob -> oven.
  EXPECT_EQ(remote, 0u);
  ASSERT_EQ(s.edges.size(), g["edges"].size() + 1);
  const Edge& r = s.edges.back();
  EXPECT_EQ(r.kind, EdgeKind::Remote);
  EXPECT_EQ(r.relation, "turn on or turn off");
  EXPECT_EQ(r.status, EdgeStatus::Provisional);
  EXPECT_EQ(r.posterior, 0.8);
  EXPECT_NE(s.find_node(r.child_id)->label.find("knob"), std::string::npos);
  EXPECT_NE(s.find_node(r.parent_id)->label.find("oven"), std::string::npos);
  for (const auto& n : g["nodes"]) {
    char b[16];
    std::snprintf(b, sizeof b, "node_%04lld", n["id"].get<long long>());
    EXPECT_EQ(to_string(by_ext.at(b)->role), n["role"].get<std::string>());
    EXPECT_EQ(by_ext.at(b)->label, n["label"].get<std::string>());
  }
}

TEST(HhofgMap, SemanticFeaturesBecomeLabelEmbeddings) {
  test::TempDir dir;
  const std::string map = dir.path("map");
  test::make_hhofg("map " + sq(test::hhofg_kitchen()) + " " + sq(map));
  const auto emb = read_hhofg_label_embeddings(map);
  std::set<std::string> labels;
  const auto g = gt_scene();
  for (const auto& n : g["nodes"]) labels.insert(n["label"].get<std::string>());
  ASSERT_EQ(emb.size(), labels.size());  // "clutter" is not a graph node
  for (const auto& [label, v] : emb) {
    EXPECT_TRUE(labels.count(label)) << label;
    ASSERT_EQ(v.size(), 16u);
    double norm = 0;
    for (float x : v) norm += double(x) * x;
    EXPECT_NEAR(norm, 1.0, 1e-6) << label;
  }
  // The label machinery takes them: the similarity of two labels is the cosine of their vectors.
  auto vectors = std::make_shared<const LabelEmbeddings>(LabelEmbeddings::from_pairs(emb, map));
  const auto sim = LabelSimilarity::create(LabelSettings{}, nullptr, vectors);
  const auto vec = [&](const std::string& l) {
    return std::find_if(emb.begin(), emb.end(), [&](const auto& p) { return p.first == l; })->second;
  };
  const auto a = vec("drawer"), b = vec("knob");
  double dot = 0;
  for (std::size_t k = 0; k < a.size(); ++k) dot += double(a[k]) * b[k];
  const LabelExplanation why = sim->explain("drawer", "knob");
  EXPECT_EQ(why.rule, "embedding") << why.detail;
  EXPECT_NEAR(why.score, std::max(0.0, dot), 1e-6);
  // The CLI takes the map folder where it takes an embeddings file.
  const auto r = fsg("label sim drawer knob --json --embeddings " + sq(map));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rule"], "embedding") << r.out;
  EXPECT_NEAR(j["score"].get<double>(), std::max(0.0, dot), 1e-6) << r.out;
}

TEST(HhofgMap, EvalScoresTheImportedMapBesideTheIngestedGraph) {
  const std::string& seq = test::hhofg_kitchen();
  test::TempDir dir;
  const std::string db = dir.path("both.fsg");
  test::make_hhofg("map " + sq(seq) + " " + sq(dir.path("reference")));
  ASSERT_EQ(fsg("import " + sq(db) + " " + sq(dir.path("reference"))).exit_code, 0);
  ASSERT_EQ(fsg("ingest " + sq(db) + " " + sq(seq) + " --scene fsg --quiet").exit_code, 0);
  for (const char* scene : {"reference", "fsg"}) {
    const test::CommandResult r = fsg("eval " + sq(db) + " --gt " + sq(seq + "/gt.json") + " --scene " + scene + " --json");
    ASSERT_EQ(r.exit_code, 0) << scene << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto g = gt_scene();
    EXPECT_EQ(j["nodes"]["overall"]["total"], g["nodes"].size()) << scene;
    if (std::string(scene) == "reference") {
      // The map was written from the ground truth: everything is retrieved.
      EXPECT_EQ(j["nodes"]["overall"]["hits"], j["nodes"]["overall"]["total"]);
      EXPECT_EQ(j["triplets"]["overall"]["hits"], j["triplets"]["overall"]["total"]);
    } else {
      EXPECT_GT(j["nodes"]["overall"]["hits"].get<int>(), 0);
    }
  }
}

struct Defect {
  const char* kind;
  const char* file;
  const char* message;
};

void PrintTo(const Defect& d, std::ostream* os) { *os << d.kind; }

class HhofgMapDefect : public ::testing::TestWithParam<Defect> {};

TEST_P(HhofgMapDefect, IsRefusedNamingTheFileAndField) {
  test::TempDir dir;
  const std::string map = dir.path("map");
  test::make_hhofg("map " + sq(test::hhofg_kitchen()) + " " + sq(map) + " --defect " + GetParam().kind);
  const test::CommandResult r = fsg("import " + sq(dir.path("x.fsg")) + " " + sq(map) + " --format hhofg");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find(map + "/" + GetParam().file + ": " + GetParam().message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path("x.fsg")));  // refused before the database is touched
}

INSTANTIATE_TEST_SUITE_P(
    Files, HhofgMapDefect,
    ::testing::Values(
        Defect{"wrong-dtype", "map_nodes.npz", "point_offsets: descr: dtype is float64, expected int64 or int32"},
        Defect{"offsets-mismatch", "map_nodes.npz", "point_offsets: element "},
        Defect{"unknown-edge-type", "final_hierarchical_graph.json",
               "edges[0].edge_type: unknown edge_type \"O-X\" (expected O-C, C-U, O-U or remote)"},
        Defect{"dangling-node", "final_hierarchical_graph.json",
               "edges[0].child_node_id: \"node_9999\" is not a node of final_hierarchical_graph.json"}),
    [](const auto& info) {
      std::string n = info.param.kind;
      std::replace(n.begin(), n.end(), '-', '_');
      return n;
    });

TEST(HhofgMap, TruncatedArchiveAndShapeMismatchAreRefused) {
  test::TempDir dir;
  const std::string map = dir.path("map");
  test::make_hhofg("map " + sq(test::hhofg_kitchen()) + " " + sq(map));
  const std::string npz = map + "/map_nodes.npz";
  const std::string whole = slurp(npz);
  std::ofstream(npz, std::ios::binary) << whole.substr(0, whole.size() - 40);
  const test::CommandResult r = fsg("import " + sq(dir.path("x.fsg")) + " " + sq(map));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(npz + ": zip: not a readable zip archive"), std::string::npos) << r.err;
  // map_nodes.json with one node fewer than node_ids.
  test::make_hhofg("map " + sq(test::hhofg_kitchen()) + " " + sq(map));
  auto j = nlohmann::json::parse(slurp(map + "/map_nodes.json"));
  j["nodes"].erase(j["nodes"].begin());
  std::ofstream(map + "/map_nodes.json") << j.dump();
  const test::CommandResult s = fsg("import " + sq(dir.path("y.fsg")) + " " + sq(map));
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.err.find(map + "/map_nodes.json: nodes: " + std::to_string(j["nodes"].size()) +
                       " nodes, but node_ids lists " + std::to_string(j["nodes"].size() + 1)),
            std::string::npos)
      << s.err;
}

}  // namespace
}  // namespace fsg
