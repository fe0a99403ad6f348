// Issue 12 items 7 and 8: `fsg import` refuses bad values and says what and
// where: the file and the JSON path, never a raw library or SQL message.
#include "tests/test_support.h"

#include "storage/internal/sqlite.h"
#include "storage/store.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace fsg {
namespace {

using json = nlohmann::json;
using test::run_fsg;
using test::TempDir;

const auto q = fsg::test::quoted;  // 'text' for a shell command line

// One scene: a cabinet (1) with a drawer (2) that has a handle (3).
json base_doc() {
  json node = {{"id", 1}, {"external_id", "cab"}, {"role", "object"}, {"label", "cabinet"}, {"score", 0.9},
               {"box_min", {0, 0, 0}}, {"box_max", {1, 1, 1}},
               {"oriented_box", {{"center", {0.5, 0.5, 0.5}}, {"half_extents", {0.5, 0.5, 0.5}}, {"rotation_wxyz", {1, 0, 0, 0}}}}};
  json drawer = {{"id", 2}, {"external_id", "drw"}, {"role", "carrier"}, {"label", "drawer"},
                 {"box_min", {0.1, 0, 0.5}}, {"box_max", {0.9, 0.1, 0.9}}};
  json handle = {{"id", 3}, {"external_id", "hdl"}, {"role", "unit"}, {"label", "handle"},
                 {"box_min", {0.4, -0.05, 0.7}}, {"box_max", {0.6, 0, 0.75}}};
  return {{"format", "fsg-graph"},
          {"version", 1},
          {"scenes",
           {{{"name", "k"},
             {"reference_view", {{"kind", "camera_pose"}, {"camera_to_world", {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1}}}},
             {"nodes", {node, drawer, handle}},
             {"edges", {{{"child", 2}, {"parent", 1}}, {{"child", 3}, {"parent", 2}}}}}}}};
}

class ImportRefusal : public ::testing::Test {
 protected:
  // Imports `doc` (or raw text) and returns stderr; the import must fail with exit 1
  // and leave the database without the scene.
  std::string refused(const std::string& text) {
    const std::string file = tmp_.path("g.json");
    test::write_text(file, text);
    const auto r = run_fsg("import " + q(db()) + " " + q(file));
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_EQ(r.out, "");
    return r.err;
  }
  std::string refused(const json& doc) { return refused(doc.dump()); }
  std::string msg(const std::string& path_and_problem) { return "fsg import: " + tmp_.path("g.json") + ": " + path_and_problem + "\n"; }
  std::string db() const { return tmp_.path("db.fsg"); }
  TempDir tmp_;
};

TEST_F(ImportRefusal, TheBaseDocumentImports) {
  const std::string file = tmp_.path("g.json");
  test::write_text(file, base_doc().dump());
  const auto r = run_fsg("import " + q(db()) + " " + q(file));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "imported scene 'k': 3 nodes, 2 edges\n");
}

TEST_F(ImportRefusal, NodeScoreOutsideTheUnitInterval) {
  json d = base_doc();
  d["scenes"][0]["nodes"][0]["score"] = -5;
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].score: -5 is outside [0, 1]"));
  d["scenes"][0]["nodes"][0]["score"] = 1e308;
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].score: 1e+308 is outside [0, 1]"));
}

TEST_F(ImportRefusal, OrientedBoxWithoutARotationOrWithANegativeExtent) {
  json d = base_doc();
  d["scenes"][0]["nodes"][0]["oriented_box"]["rotation_wxyz"] = {0, 0, 0, 0};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].oriented_box.rotation_wxyz: is not a unit quaternion (norm 0)"));
  d = base_doc();
  d["scenes"][0]["nodes"][0]["oriented_box"]["half_extents"] = {0.5, -0.1, 0.5};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].oriented_box.half_extents: half extents must not be negative"));
}

TEST_F(ImportRefusal, NegativeCounts) {
  json d = base_doc();
  d["scenes"][0]["nodes"][1]["point_count"] = -5;
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[1].point_count: -5 is outside [0, 4611686018427387904]"));
}

TEST_F(ImportRefusal, NonRigidReferenceView) {
  json d = base_doc();
  json m = d["scenes"][0]["reference_view"]["camera_to_world"];
  for (int i = 0; i < 12; ++i) m[static_cast<std::size_t>(i)] = 2 * m[static_cast<std::size_t>(i)].get<double>();
  d["scenes"][0]["reference_view"]["camera_to_world"] = m;
  EXPECT_EQ(refused(d), msg("scenes[0].reference_view.camera_to_world: is not rigid: rotation part is not orthonormal "
                            "(max |R^T R - I| = 3)"));
}

TEST_F(ImportRefusal, NulInsideALabel) {
  json d = base_doc();
  d["scenes"][0]["nodes"][2]["label"] = std::string("han\0dle", 7);
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[2].label: contains a NUL character"));
}

TEST_F(ImportRefusal, ParentEdgeCyclesOfLengthTwoAndThree) {
  json d = base_doc();
  d["scenes"][0]["edges"].push_back({{"child", 1}, {"parent", 2}});
  EXPECT_EQ(refused(d), msg("scenes[0].edges[2]: closes a cycle of parent edges (1 -> 2 -> 1)"));
  d = base_doc();
  d["scenes"][0]["edges"].push_back({{"child", 1}, {"parent", 3}, {"kind", "remote"}});
  EXPECT_EQ(refused(d), msg("scenes[0].edges[2]: closes a cycle of parent edges (1 -> 3 -> 2 -> 1)"));
}

TEST_F(ImportRefusal, NumberOverflowNamesThePath) {
  std::string text = base_doc().dump();
  text.replace(text.find("0.9"), 3, "1e400");
  EXPECT_EQ(refused(text), msg("scenes[0].nodes[0].score: number 1e400 is out of range (beyond the largest double)"));
}

TEST_F(ImportRefusal, DuplicateExternalIdsAndEdgesAreNotSqlErrors) {
  json d = base_doc();
  d["scenes"][0]["nodes"][1]["external_id"] = "cab";
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[1].external_id: duplicate external id 'cab' (also nodes[0])"));
  d = base_doc();
  d["scenes"][0]["edges"].push_back({{"child", 2}, {"parent", 1}, {"kind", "part"}});
  EXPECT_EQ(refused(d), msg("scenes[0].edges[2]: duplicate part edge 2 -> 1 (also edges[0])"));
}

TEST_F(ImportRefusal, NodeIdBeyondInt64) {
  std::string text = base_doc().dump();
  text.replace(text.find("\"id\":1,"), 7, "\"id\":9223372036854775808,");
  EXPECT_EQ(refused(text), msg("scenes[0].nodes[0].id: 9223372036854775808 is outside [1, 9223372036854775807]"));
}

TEST_F(ImportRefusal, TwoScenesWithOneName) {
  json d = base_doc();
  d["scenes"].push_back(d["scenes"][0]);
  EXPECT_EQ(refused(d), msg("scenes[1].name: duplicate scene name 'k' (also scenes[0])"));
  // Across two files of one import: the input's fault, named as such.
  const std::string a = tmp_.path("a.json"), b = tmp_.path("b.json");
  test::write_text(a, base_doc().dump());
  test::write_text(b, base_doc().dump());
  const auto r = run_fsg("import " + q(db()) + " " + q(a) + " " + q(b));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg import: " + b + ": scenes[0].name: scene 'k' is also imported from " + a + ": scenes[0].name\n");
}

TEST_F(ImportRefusal, ADirectoryIsNotAnEmptyDocument) {
  const auto r = run_fsg("import " + q(db()) + " " + q(tmp_.dir().string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg import: '" + tmp_.dir().string() + "' is a directory, not a file\n");
  test::write_text(tmp_.path("empty.json"), "");
  const auto e = run_fsg("import " + q(db()) + " " + q(tmp_.path("empty.json")));
  EXPECT_EQ(e.err, "fsg import: " + tmp_.path("empty.json") + ": not valid JSON: the file is empty\n");
}

TEST_F(ImportRefusal, SyntaxErrorsGiveLineColumnAndPath) {
  const std::string err = refused(std::string("{\"format\": \"fsg-graph\", \"version\": 1,\n \"scenes\": [{\"name\": \"k\", \"nodes\": [tru]}]}"));
  EXPECT_EQ(err, msg("not valid JSON: line 2, column 40 (in scenes[0].nodes[0]): syntax error while parsing value - "
                     "invalid literal; last read: '\"nodes\": [tru]'"));
}

TEST_F(ImportRefusal, SceneFun3DErrorsNameThePathToo) {
  const std::string text =
      R"({"scene_id": "s1", "node_list": [{"node_id": "a", "label": "door", "is_functional_part_like": false,
          "geometry": {"bbox_min": [0, 0, 0], "bbox_max": [1, 1, 1e400]}}]})";
  EXPECT_EQ(refused(text), msg("node_list[0].geometry.bbox_max[2]: number 1e400 is out of range (beyond the largest double)"));
  const std::string nul =
      R"({"scene_id": "s1", "node_list": [{"node_id": "a", "label": "do\u0000or", "is_functional_part_like": false,
          "geometry": {"bbox_min": [0, 0, 0], "bbox_max": [1, 1, 1]}}]})";
  EXPECT_EQ(refused(nul), msg("node_list[0].label: contains a NUL character"));
}

// When SQLite rolls the whole transaction back by itself (it may on an I/O
// error or a full disk inside a statement; here a trigger forces it), the
// error of that statement is reported, not "no such savepoint" from undoing
// write_scene_graph's savepoint that no longer exists.
TEST(ImportRollback, AnErrorThatEndsTheTransactionIsReportedAsItself) {
  TempDir tmp;
  const std::string db = tmp.path("t.fsg");
  { Store s = Store::open(db, OpenOptions{OpenOptions::Mode::Create}); }
  {
    sql::Database raw(db, sql::Database::Mode::ReadWrite);
    raw.exec("CREATE TRIGGER boom BEFORE INSERT ON edges BEGIN SELECT RAISE(ROLLBACK, 'the disk went away'); END");
  }
  Store s = Store::open(db);
  SceneGraph g;
  g.scene.name = "x";
  for (NodeId id : {1, 2}) {
    Node n;
    n.id = id;
    n.label = "box";
    n.box = Box3::from_min_max(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
    n.centroid = n.box.center();
    g.nodes.push_back(n);
  }
  Edge e;
  e.child_id = 2;
  e.parent_id = 1;
  g.edges.push_back(e);
  try {
    Store::Transaction tx(s);
    s.write_scene_graph(g);
    tx.commit();
    FAIL() << "the trigger did not fire";
  } catch (const StoreError& err) {
    EXPECT_EQ(std::string(err.what()).find("savepoint"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("the disk went away"), std::string::npos) << err.what();
  }
  EXPECT_TRUE(s.scenes().empty());
}

// An I/O error in the middle of the import transaction is reported as that
// error (not "no such savepoint"), and leaves the database as it was.
TEST_F(ImportRefusal, AnIoErrorMidImportIsReportedAndRolledBack) {
  ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(test::source_path("examples/kitchen-graph.json"))).exit_code, 0);
  json d = base_doc();
  d["scenes"][0]["name"] = "big";
  // Enough geometry that the transaction cannot fit under the file size limit.
  json xyz = json::array(), rgb = json::array();
  for (int i = 0; i < 300000; ++i) xyz.push_back(i * 1e-3), rgb.push_back(i % 256);
  d["scenes"][0]["nodes"][0]["points"] = {{"xyz", xyz}, {"rgb", rgb}};
  const std::string file = tmp_.path("big.json");
  test::write_text(file, d.dump());
  const auto size_before = std::filesystem::file_size(db());
  // ulimit -f counts 1024-byte blocks; SIGXFSZ is ignored so write() fails with EFBIG.
  const auto r = test::run_fsg_as("trap '' XFSZ; ulimit -f " + std::to_string(size_before / 1024 + 64) + "; ",
                                  "import " + q(db()) + " " + q(file));
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_EQ(r.err.find("savepoint"), std::string::npos) << r.err;
  EXPECT_EQ(r.err, "fsg import: database '" + db() + "': disk I/O error\n");  // EFBIG from write()
  Store s = Store::open(db(), OpenOptions{OpenOptions::Mode::ReadOnly});
  EXPECT_EQ(s.check_integrity(), "ok");
  ASSERT_EQ(s.scenes().size(), 1u);
  EXPECT_EQ(s.scenes()[0].name, "demo_kitchen");
}

// ---- issue 20 item 6: values storage cannot represent are refused, naming the field ----

TEST_F(ImportRefusal, PointCoordinatesBeyondFloat32) {
  // Stored as float32 they became inf, exported as null: export -> import failed.
  json d = base_doc();
  d["scenes"][0]["nodes"][0]["points"] = {{"xyz", {0.5, 0.5, 0.5, 1e39, 0.5, 0.5}}};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].points.xyz[3]: 1e+39 is beyond the float32 range points are stored in "
                            "(|x| <= 3.4e+38)"));
  d["scenes"][0]["nodes"][0]["points"] = {{"xyz", {0.5, 0.5, 0.5, 0.5, -3.5e38, 0.5}}};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].points.xyz[4]: -3.5e+38 is beyond the float32 range points are stored "
                            "in (|x| <= 3.4e+38)"));
  // The largest float itself is representable, and comes back exactly.
  d["scenes"][0]["nodes"][0]["points"] = {{"xyz", {0.5, 0.5, 0.5, 3.4028234663852886e38, 0.5, 0.5}}};
  const std::string file = tmp_.path("g.json");
  test::write_text(file, d.dump());
  ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(file)).exit_code, 0);
  const auto out = run_fsg("export " + q(db()) + " --geometry");
  ASSERT_EQ(out.exit_code, 0) << out.err;
  const json back = json::parse(out.out);
  EXPECT_EQ(back["scenes"][0]["nodes"][0]["points"]["xyz"][3].get<double>(), 3.4028234663852886e38);
}

TEST_F(ImportRefusal, BoxesOfInfiniteSizeOrVolume) {
  json d = base_doc();
  d["scenes"][0]["nodes"][0]["box_min"] = {-1e308, 0, 0};
  d["scenes"][0]["nodes"][0]["box_max"] = {1e308, 1, 1};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].box_max: the box from box_min to box_max has an infinite size or volume"));
  d = base_doc();  // every side finite (1e200), the volume not
  d["scenes"][0]["nodes"][1]["box_max"] = {1e200, 1e200, 1e200};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[1].box_max: the box from box_min to box_max has an infinite size or volume"));
  d = base_doc();
  d["scenes"][0]["nodes"][0]["oriented_box"]["half_extents"] = {1e308, 1, 1};
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[0].oriented_box.half_extents: the box has an infinite size or volume"));
}

TEST_F(ImportRefusal, AnEmptyLabel) {
  json d = base_doc();
  d["scenes"][0]["nodes"][2]["label"] = "";
  EXPECT_EQ(refused(d), msg("scenes[0].nodes[2].label: is empty"));
}

// Item 22: a document without scenes is refused and creates no database.
TEST_F(ImportRefusal, NoScenesAtAll) {
  json d = base_doc();
  d["scenes"] = json::array();
  EXPECT_EQ(refused(d), msg("scenes: is empty: the document holds no scene to import"));
  EXPECT_FALSE(std::filesystem::exists(db()));
}

// Item 22: a database given as the file to import is named as one.
TEST_F(ImportRefusal, ADatabaseIsNotAGraphFile) {
  const std::string file = tmp_.path("g.json");
  test::write_text(file, base_doc().dump());
  ASSERT_EQ(run_fsg("import " + q(db()) + " " + q(file)).exit_code, 0);
  const auto r = run_fsg("import " + q(db()) + " " + q(db()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg import: " + db() + ": is an SQLite database (an fsg database?), not a graph file; import "
                   "reads fsg-graph JSON or SceneFun3D JSON (`fsg export DB` writes the first)\n");
}

}  // namespace
}  // namespace fsg
