// Label votes per node (schema version 6, docs/storage.md): written, replaced
// and read back; refused when malformed; carried by write_scene_graph /
// read_scene_graph (push and pull) and by the fsg-graph JSON (export and
// import). On both backends (FSG_TEST_BACKEND=postgres: the pg.test_store entries).
#include "storage/interchange/graph_json.h"
#include "storage/store.h"
#include "tests/test_support.h"

#include <cmath>
#include <limits>

using namespace fsg;
using fsg::test::TempDir;

namespace {

class LabelVotesStore : public ::testing::Test {
 protected:
  void SetUp() override {
    FSG_REQUIRE_BACKEND();
    OpenOptions o;
    o.mode = OpenOptions::Mode::Create;
    store = std::make_unique<Store>(Store::open(test::store_address(tmp, "votes.fsg"), o));
  }
  TempDir tmp;
  std::unique_ptr<Store> store;
};

// An oven the detector also called a stove, and a knob with no votes.
SceneGraph oven_scene(const std::string& name) {
  SceneGraph g;
  g.scene.name = name;
  g.nodes = {test::box_node(7, "stove", Role::Object, {0, 0, 0}, {0.6, 0.6, 0.9}),
             test::box_node(9, "knob", Role::Unit, {0.1, -0.02, 0.8}, {0.14, 0, 0.84})};
  for (Node& n : g.nodes) n.external_id = n.label;
  g.label_votes = {{7, {{"oven", 1.25}, {"stove", 2.5}}}};
  return g;
}

std::string error_of(Store& s, NodeId id, const LabelVotes& v) {
  try {
    s.set_label_votes(id, v);
  } catch (const StoreError& e) {
    EXPECT_EQ(e.kind(), StoreError::Kind::Invalid);
    return e.what();
  }
  return "(stored)";
}

}  // namespace

TEST_F(LabelVotesStore, SetReplacesAndSceneReadsThemByNode) {
  const SceneId scene = store->write_scene_graph(oven_scene("k"));
  const NodeId oven = store->find_node_by_external_id(scene, "stove")->id;
  const NodeId knob = store->find_node_by_external_id(scene, "knob")->id;
  using Votes = std::vector<std::pair<NodeId, LabelVotes>>;
  EXPECT_EQ(store->scene_label_votes(scene), (Votes{{oven, {{"oven", 1.25}, {"stove", 2.5}}}}));
  store->set_label_votes(knob, {{"knob", 0.5}});
  store->set_label_votes(oven, {{"oven", 3.0}});  // replaces both
  EXPECT_EQ(store->scene_label_votes(scene), (Votes{{oven, {{"oven", 3.0}}}, {knob, {{"knob", 0.5}}}}));
  store->set_label_votes(knob, {});  // removes
  EXPECT_EQ(store->scene_label_votes(scene), (Votes{{oven, {{"oven", 3.0}}}}));
  // Another scene's votes are its own; deleting a scene removes its votes with its nodes.
  const SceneId other = store->write_scene_graph(oven_scene("k2"));
  EXPECT_EQ(store->scene_label_votes(other).size(), 1u);
  store->delete_scene(scene);
  EXPECT_EQ(store->scene_label_votes(other).size(), 1u);
  EXPECT_TRUE(store->scene_label_votes(scene).empty());
}

// A node merged away loses its votes, as it loses its points: the survivor's
// include them, and a retired node is then the same whichever batch its merge
// fell in (Python's resume test compared a resumed ingest's export with an
// uninterrupted one's and found a merged node's votes on one side only).
TEST_F(LabelVotesStore, AMergedAwayNodeLosesItsVotesAndTheSurvivorKeepsItsOwn) {
  const SceneId scene = store->write_scene_graph(oven_scene("k"));
  const NodeId oven = store->find_node_by_external_id(scene, "stove")->id;
  const NodeId knob = store->find_node_by_external_id(scene, "knob")->id;
  store->set_label_votes(knob, {{"knob", 0.5}});
  store->merge_node({knob, oven, 3});
  using Votes = std::vector<std::pair<NodeId, LabelVotes>>;
  EXPECT_EQ(store->scene_label_votes(scene), (Votes{{oven, {{"oven", 1.25}, {"stove", 2.5}}}}));
}

TEST_F(LabelVotesStore, MalformedVotesAreRefusedNamingTheNodeAndLabel) {
  const SceneId scene = store->write_scene_graph(oven_scene("k"));
  const NodeId oven = store->find_node_by_external_id(scene, "stove")->id;
  const std::string id = std::to_string(oven);
  EXPECT_EQ(error_of(*store, oven, {{"", 1.0}}), "label votes of node " + id + ": an empty label");
  EXPECT_EQ(error_of(*store, oven, {{"oven", 0.0}}),
            "label votes of node " + id + ": the vote for 'oven' is 0.000000 (expected a finite number above 0)");
  EXPECT_EQ(error_of(*store, oven, {{"oven", std::numeric_limits<double>::quiet_NaN()}}).find("the vote for 'oven' is "),
            std::string("label votes of node " + id + ": ").size());
  // A refused write leaves the stored votes as they were.
  EXPECT_EQ(store->scene_label_votes(scene).front().second, (LabelVotes{{"oven", 1.25}, {"stove", 2.5}}));
}

TEST_F(LabelVotesStore, SceneGraphCopyAndJsonRoundTripKeepTheVotes) {
  const SceneId scene = store->write_scene_graph(oven_scene("k"));
  const SceneGraph read = store->read_scene_graph(scene, false);
  ASSERT_EQ(read.label_votes.size(), 1u);
  EXPECT_EQ(read.label_votes[0].second, (LabelVotes{{"oven", 1.25}, {"stove", 2.5}}));
  // Push/pull copy a scene by read_scene_graph -> write_scene_graph: the
  // copy's ids are new (the first scene holds 7 and 9), the votes follow them.
  SceneGraph copy = read;
  copy.scene.name = "copy";
  const SceneId copied = store->write_scene_graph(copy);
  const NodeId copied_oven = store->find_node_by_external_id(copied, "stove")->id;
  EXPECT_NE(copied_oven, read.label_votes[0].first);
  EXPECT_EQ(store->scene_label_votes(copied),
            (std::vector<std::pair<NodeId, LabelVotes>>{{copied_oven, {{"oven", 1.25}, {"stove", 2.5}}}}));
  // Export -> import: the node's "label_votes" member.
  const std::string text = write_graph_json({read}, false);
  const std::size_t votes_at = text.find("\"label_votes\": {");
  ASSERT_NE(votes_at, std::string::npos) << text;
  EXPECT_LT(text.find("\"oven\": 1.25,", votes_at), text.find("\"stove\": 2.5", votes_at)) << text;
  EXPECT_EQ(text.find("\"label_votes\"", votes_at + 1), std::string::npos) << "only the stove has votes: " << text;
  const std::vector<SceneGraph> back = read_graph_json(text, "export.json");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].label_votes, read.label_votes);
}

TEST(LabelVotesJson, BadVotesAreRefusedWithTheirPath) {
  const std::string base = write_graph_json({oven_scene("k")}, false);
  EXPECT_EQ(test::graph_json_error(test::with_replaced(base, "\"oven\": 1.25", "\"oven\": -1"), "v.json"),
            "v.json: scenes[0].nodes[0].label_votes.oven: a label vote must be above 0 (got -1)");
  EXPECT_EQ(test::graph_json_error(test::with_replaced(base, "\"oven\": 1.25", "\"\": 1.25"), "v.json"),
            "v.json: scenes[0].nodes[0].label_votes: a label vote has an empty label");
  EXPECT_EQ(test::graph_json_error(test::with_replaced(base, "\"oven\": 1.25", "\"oven\": \"many\""), "v.json"),
            "v.json: scenes[0].nodes[0].label_votes.oven: expected a number");
}
