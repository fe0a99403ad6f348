// The public library API (fsg/query.h): typed rows, errors as results, frames.
#include "tests/test_support.h"

#include "fsg/query.h"

TEST(QueryApi, TypedRowsWithEigenGeometryAndPath) {
  fsg::test::TempDir tmp;
  const fsg::ql::Database db = fsg::ql::Database::open(fsg::test::import_kitchen(tmp));
  ASSERT_TRUE(db.ok()) << db.error();
  fsg::ql::Connection conn = db.connect();
  const fsg::ql::Result r = conn.execute(R"(handle <- drawer[1 from top] <- ="cabinet" near kettle)");
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.rows().size(), 2u);
  const fsg::ql::Row& row = r.rows()[0];
  EXPECT_EQ(row.external_id, "cab-1-h00");
  EXPECT_EQ(row.role, "unit");
  EXPECT_EQ(row.box_min, Eigen::Vector3d(0.22, 1.35, 0.74));
  EXPECT_EQ(row.box_max, Eigen::Vector3d(0.38, 1.38, 0.76));
  EXPECT_DOUBLE_EQ(row.confidence, 0.85 * 0.9);  // handle->drawer 0.85, drawer->cabinet 0.90, exact labels
  ASSERT_EQ(row.path.size(), 3u);
  EXPECT_EQ(row.path[1].external_id, "cab-1-d00");
  EXPECT_EQ(row.path[1].term, 1);
  EXPECT_EQ(*row.path[0].posterior, 0.85);
  EXPECT_EQ(row.path[0].arrow, "<-");
  EXPECT_FALSE(row.path[2].posterior.has_value());
  // The carrier's frame: the cabinet faces south, so the drawer is approached from -y.
  const auto f = conn.frame(row.path[2].id);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->front.y(), -1.0, 1e-12);
  EXPECT_NEAR(f->right.x(), 1.0, 1e-12);
  EXPECT_EQ(f->source, "part children");
}

TEST(QueryApi, ErrorsAndNotesComeBackAsResults) {
  fsg::test::TempDir tmp;
  fsg::ql::Connection conn = fsg::ql::Database::open(fsg::test::import_kitchen(tmp)).connect();
  const fsg::ql::Result bad = conn.execute("knob nera lamp");
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "line 1, column 6: unknown predicate 'nera' (did you mean 'near'?)\n  knob nera lamp\n       ^^^^");
  const fsg::ql::Result utf8 = conn.execute("knob <- \"dra\x8c\"");
  EXPECT_EQ(utf8.error(), "line 1, column 13: invalid UTF-8 (queries are UTF-8 text)\n  knob <- \"dra\x8c\"\n              ^");
  const fsg::ql::Result empty = conn.execute("unicorn");
  EXPECT_TRUE(empty.ok());
  EXPECT_TRUE(empty.rows().empty());
  EXPECT_EQ(empty.note(), "term 'unicorn' matched no node in scene 'demo_kitchen'");
  const fsg::ql::Result count = conn.execute("count knob <- \"control panel\"");
  EXPECT_EQ(count.kind(), fsg::ql::StatementKind::Count);
  EXPECT_EQ(count.count(), 5);
  fsg::ql::QueryOptions limited;
  limited.limit = 2;
  const fsg::ql::Result lim = conn.execute("knob <- \"control panel\"", limited);
  EXPECT_EQ(lim.rows().size(), 2u);
  EXPECT_EQ(lim.total_rows(), 5u);
  EXPECT_EQ(lim.note(), "showing 2 of 5 rows");

  const fsg::ql::Database missing = fsg::ql::Database::open(tmp.path("nope.fsg"));
  EXPECT_FALSE(missing.ok());
  fsg::ql::Connection dead = missing.connect();
  EXPECT_FALSE(dead.execute("knob").ok());
  EXPECT_EQ(dead.execute("knob").error(), missing.error());
}

TEST(QueryApi, ScenesLabelsAndNodeRefsForCompletion) {
  fsg::test::TempDir tmp;
  fsg::ql::Connection conn = fsg::ql::Database::open(fsg::test::import_kitchen(tmp)).connect();
  EXPECT_EQ(conn.scenes(), (std::vector<std::string>{"demo_kitchen"}));
  EXPECT_FALSE(conn.use_scene("nope"));
  EXPECT_TRUE(conn.use_scene("demo_kitchen"));
  EXPECT_EQ(conn.current_scene(), "demo_kitchen");
  const auto labels = conn.labels("demo_kitchen");
  EXPECT_EQ(labels.size(), 17u);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "control panel"), labels.end());
  const auto refs = conn.node_refs("demo_kitchen");
  EXPECT_EQ(refs.size(), 76u);  // 38 nodes, each by #id and #external-id
  EXPECT_NE(std::find(refs.begin(), refs.end(), "#oven-1-k3"), refs.end());
  const auto& kw = fsg::ql::language_keywords();
  EXPECT_NE(std::find(kw.begin(), kw.end(), "near"), kw.end());
  EXPECT_NE(std::find(kw.begin(), kw.end(), "farthest"), kw.end());
}

namespace {

// A cabinet with two drawers, each with a handle; the right drawer and its
// handle are tentative (an ingest found them unlikely to exist).
std::string tentative_db(const fsg::test::TempDir& tmp) {
  const std::string json = tmp.path("t.json"), db = fsg::test::store_address(tmp, "t.fsg");
  fsg::test::write_text(json, R"({"format": "fsg-graph", "version": 1, "scenes": [{"name": "t", "nodes": [
    {"id": 1, "role": "object", "label": "cabinet", "box_min": [0, 0, 0], "box_max": [1, 0.5, 0.8], "existence": 1},
    {"id": 2, "role": "carrier", "label": "drawer", "box_min": [0, -0.02, 0.4], "box_max": [0.5, 0, 0.8], "existence": 0.99},
    {"id": 3, "role": "carrier", "label": "drawer", "box_min": [0.5, -0.02, 0.4], "box_max": [1, 0, 0.8],
     "existence": 0.2, "tentative": true},
    {"id": 4, "role": "unit", "label": "handle", "box_min": [0.2, -0.05, 0.6], "box_max": [0.3, -0.02, 0.62], "existence": 0.98},
    {"id": 5, "role": "unit", "label": "handle", "box_min": [0.7, -0.05, 0.6], "box_max": [0.8, -0.02, 0.62],
     "existence": 0.3, "tentative": true}],
   "edges": [{"child": 2, "parent": 1}, {"child": 3, "parent": 1}, {"child": 4, "parent": 2}, {"child": 5, "parent": 3}]}]})");
  const auto r = fsg::test::run_fsg("import '" + db + "' '" + json + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return db;
}

std::vector<std::int64_t> ids(const fsg::ql::Result& r) {
  std::vector<std::int64_t> out;
  for (const auto& row : r.rows()) out.push_back(row.id);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(QueryApi, TentativeNodesAnswerOnlyWhenAskedFor) {
  fsg::test::TempDir tmp;
  fsg::ql::Connection conn = fsg::ql::Database::open(tentative_db(tmp)).connect();
  // By default the tentative drawer and its handle are left out, also as
  // intermediate nodes of a chain.
  const fsg::ql::Result plain = conn.execute("handle <- drawer <- cabinet");
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(ids(plain), (std::vector<std::int64_t>{4}));
  ASSERT_TRUE(plain.rows()[0].existence);
  EXPECT_DOUBLE_EQ(*plain.rows()[0].existence, 0.98);
  EXPECT_FALSE(plain.rows()[0].tentative);
  EXPECT_EQ(conn.execute("count drawer").count(), 1);
  // The option lets them answer, flagged.
  fsg::ql::QueryOptions all;
  all.include_tentative = true;
  const fsg::ql::Result both = conn.execute("handle <- drawer <- cabinet", all);
  EXPECT_EQ(ids(both), (std::vector<std::int64_t>{4, 5}));
  for (const auto& row : both.rows()) EXPECT_EQ(row.tentative, row.id == 5);
  // A filter on existence asks for them on its term only.
  EXPECT_EQ(ids(conn.execute("drawer{existence < 0.5}")), (std::vector<std::int64_t>{3}));
  EXPECT_EQ(ids(conn.execute("drawer{exists >= 0}")), (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(ids(conn.execute("handle <- drawer{existence >= 0}")), (std::vector<std::int64_t>{4}));
  // An empty answer says what was left out.
  const fsg::ql::Result none = conn.execute("handle <- drawer[2 from left]");
  EXPECT_TRUE(none.rows().empty());
  EXPECT_NE(none.note().find("tentative nodes were left out"), std::string::npos) << none.note();
  EXPECT_NE(none.note().find("ask for them with --tentative or a filter"), std::string::npos) << none.note();
  // Other front ends name their own way of asking (Python: tentative=True).
  fsg::ql::QueryOptions python;
  python.tentative_hint = "tentative=True";
  const fsg::ql::Result named = conn.execute("handle <- drawer[2 from left]", python);
  EXPECT_NE(named.note().find("ask for them with tentative=True or a filter"), std::string::npos) << named.note();
  // Nodes without an existence (imported graphs) count as certain.
  fsg::test::TempDir other;
  fsg::ql::Connection k = fsg::ql::Database::open(fsg::test::import_kitchen(other)).connect();
  const fsg::ql::Result kr = k.execute("cabinet{existence >= 1}");
  EXPECT_FALSE(kr.rows().empty());
  EXPECT_FALSE(kr.rows()[0].existence);
}
