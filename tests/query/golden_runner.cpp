// Golden tests written in the query language itself: tests/query/golden/*.fsgq.
//
// File format:
//   @db kitchen                      the bundled examples/kitchen-graph.json, or
//   @db scenefun3d 420683 469011     SceneFun3D scenes from ../shared (skipped when absent), or
//   @db file tests/query/golden/X.json   a hand-made fsg-graph file of the repository
//                                    (several files: their scenes in one database, in order)
//   -- a comment
//   > QUERY                          one statement (run through fsg::ql::Connection)
//   >> MORE                          continues the statement on a new line
//   # REASON                         one line: why these rows, from the input graph (required)
//   expected output lines            (format_compact: rows, count, plan, notes, errors)
//   (a blank line ends the case)
// FSG_GOLDEN_UPDATE=1 writes each file with the actual outputs (reasons and
// comments kept) to golden-update/ in the working directory and FAILS the
// test: an update is a diff to review, never a pass.
#include "tests/test_support.h"

#include "fsg/query.h"
#include "query/format.h"
#include "storage/interchange/graph_json.h"
#include "storage/interchange/scenefun3d.h"
#include "storage/store.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct Case {
  int line{0};
  std::string query, reason, expected;
};

struct GoldenFile {
  std::vector<std::string> db;  // "kitchen", "scenefun3d" + scene ids, or "file" + path
  std::vector<Case> cases;
  std::vector<std::string> errors;  // malformed cases: file:line: what
  // The file as lines, with each case's expected output replaced by a marker
  // (its index), for writing the updated file.
  std::vector<std::string> layout;
};

GoldenFile read_golden(const std::string& path) {
  GoldenFile g;
  std::ifstream in(path);
  std::string line;
  int no = 0;
  Case* cur = nullptr;
  bool in_expected = false;
  auto where = [&] { return std::filesystem::path(path).filename().string() + ":" + std::to_string(no) + ": "; };
  while (std::getline(in, line)) {
    ++no;
    if (line.rfind("@db ", 0) == 0) {
      std::istringstream w(line.substr(4));
      for (std::string s; w >> s;) g.db.push_back(s);
    } else if (line.rfind(">> ", 0) == 0 && cur && cur->reason.empty() && !in_expected) {
      cur->query += "\n" + line.substr(3);
    } else if (line.rfind("> ", 0) == 0) {
      if (cur && cur->reason.empty()) g.errors.push_back(where() + "case '" + cur->query + "' has no '# reason' line");
      if (in_expected) g.layout.push_back("\x01" + std::to_string(g.cases.size() - 1));
      g.cases.push_back({no, line.substr(2), "", ""});
      cur = &g.cases.back();
      in_expected = false;
    } else if (line.empty()) {
      if (cur && cur->reason.empty()) g.errors.push_back(where() + "case '" + cur->query + "' has no '# reason' line");
      if (in_expected) g.layout.push_back("\x01" + std::to_string(g.cases.size() - 1));
      cur = nullptr;
      in_expected = false;
    } else if (cur && !in_expected && line.rfind("# ", 0) == 0) {
      if (!cur->reason.empty()) g.errors.push_back(where() + "a case has one reason line");
      cur->reason = line.substr(2);
      if (cur->reason.size() < 10) g.errors.push_back(where() + "the reason is too short to say why these rows");
    } else if (cur) {
      if (!in_expected) g.layout.push_back("\x01" + std::to_string(g.cases.size() - 1));
      in_expected = true;
      cur->expected += line + "\n";
      continue;
    }
    g.layout.push_back(line);
  }
  if (cur && cur->reason.empty()) g.errors.push_back(where() + "case '" + cur->query + "' has no '# reason' line");
  if (in_expected) g.layout.push_back("\x01" + std::to_string(g.cases.size() - 1));
  return g;
}

// The layout with the given outputs in place of the markers (a marker may
// appear twice when the output ends the file and then a blank line: once).
std::string rewrite(const GoldenFile& g, const std::vector<std::string>& outputs) {
  std::string out;
  std::vector<bool> done(outputs.size(), false);
  for (const std::string& l : g.layout) {
    if (!l.empty() && l[0] == '\x01') {
      const std::size_t k = std::stoul(l.substr(1));
      if (!done[k]) out += outputs[k];
      done[k] = true;
      continue;
    }
    out += l + "\n";
    // A case whose expected output was empty gets it right after its reason.
    if (l.rfind("# ", 0) == 0)
      for (std::size_t k = 0; k < g.cases.size(); ++k)
        if (!done[k] && g.cases[k].expected.empty() && "# " + g.cases[k].reason == l) out += outputs[k], done[k] = true;
  }
  return out;
}

std::string build_db(const GoldenFile& g, const fsg::test::TempDir& tmp) {
  const std::string db = fsg::test::store_address(tmp, "golden.fsg");  // or a database on the test server
  fsg::OpenOptions o;
  o.mode = fsg::OpenOptions::Mode::Create;
  fsg::Store store = fsg::Store::open(db, o);
  if (g.db.at(0) == "kitchen" || g.db.at(0) == "file") {
    std::vector<std::string> files(g.db.begin() + 1, g.db.end());  // `@db file A.json B.json`: one scene database of both
    if (g.db.at(0) == "kitchen") files = {"examples/kitchen-graph.json"};
    for (const std::string& file : files)
      for (const fsg::SceneGraph& sg : fsg::read_graph_json_file(fsg::test::source_path(file))) store.write_scene_graph(sg);
  } else {
    const std::string dir = fsg::test::shared_data("scenefun3d-graphs");
    for (std::size_t i = 1; i < g.db.size(); ++i)
      store.write_scene_graph(fsg::read_scenefun3d_file(dir + "/" + g.db[i] + ".json"));
  }
  return db;
}

std::string trim_lines(const std::string& s) {
  std::istringstream in(s);
  std::string out, line;
  while (std::getline(in, line)) {
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, Matches) {
  FSG_REQUIRE_BACKEND();
  const std::string path = fsg::test::source_path("tests/query/golden/" + GetParam());
  const GoldenFile g = read_golden(path);
  ASSERT_FALSE(g.db.empty()) << path << ": no @db line";
  ASSERT_FALSE(g.cases.empty()) << path << ": no cases";
  for (const std::string& e : g.errors) ADD_FAILURE() << e;
  if (g.db[0] == "scenefun3d") {
    FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
    (void)dir;
  }
  fsg::test::TempDir tmp;
  const std::string db = build_db(g, tmp);
  const fsg::ql::Database database = fsg::ql::Database::open(db);
  ASSERT_TRUE(database.ok()) << database.error();
  fsg::ql::Connection conn = database.connect();
  std::vector<std::string> outputs;
  for (const Case& c : g.cases) outputs.push_back(trim_lines(fsg::ql::format_compact(conn.execute(c.query))));
  if (std::getenv("FSG_GOLDEN_UPDATE") != nullptr) {
    std::filesystem::create_directories("golden-update");
    const std::string out = "golden-update/" + GetParam();
    fsg::test::write_text(out, rewrite(g, outputs));
    FAIL() << "FSG_GOLDEN_UPDATE is set: wrote " << std::filesystem::absolute(out).string()
           << " with the actual outputs and compared nothing; review the diff against " << path << ", copy it over, "
           << "and run again without FSG_GOLDEN_UPDATE";
  }
  for (std::size_t k = 0; k < g.cases.size(); ++k)
    EXPECT_EQ(outputs[k], g.cases[k].expected)
        << GetParam() << ":" << g.cases[k].line << ": > " << g.cases[k].query << "\n  # " << g.cases[k].reason;
}

// The format's own rules: every case states why, and update mode cannot pass.
TEST(GoldenFormat, EveryCaseNeedsAReasonAndUpdateModeFails) {
  fsg::test::TempDir tmp;
  fsg::test::write_text(tmp.path("g.fsgq"), "@db kitchen\n> cabinet\ncab-1 cabinet [object] conf=1.000\n\n"
                                            "> kettle\n# the only node labelled kettle\nkettle-1 kettle [object] conf=1.000\n");
  const GoldenFile g = read_golden(tmp.path("g.fsgq"));
  ASSERT_EQ(g.cases.size(), 2u);
  EXPECT_EQ(g.errors, (std::vector<std::string>{"g.fsgq:4: case 'cabinet' has no '# reason' line"}));
  EXPECT_EQ(g.cases[1].reason, "the only node labelled kettle");
  EXPECT_EQ(rewrite(g, {"A\n", "B\n"}),
            "@db kitchen\n> cabinet\nA\n\n> kettle\n# the only node labelled kettle\nB\n");
  // Update mode: the same runner on a real file fails (run in a child, so this test's own result stands).
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string cmd = "cd '" + tmp.dir().string() + "' && FSG_GOLDEN_UPDATE=1 timeout -k 5 120 '" + self +
                          "' --gtest_filter='Query/Golden.Matches/kitchen_terms' > out.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_NE(rc, 0) << "update mode passed";
  EXPECT_NE(fsg::test::read_text(tmp.path("out.txt")).find("FSG_GOLDEN_UPDATE is set"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(tmp.path("golden-update/kitchen_terms.fsgq")));
}

std::vector<std::string> golden_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(fsg::test::source_path("tests/query/golden")))
    if (e.path().extension() == ".fsgq") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

INSTANTIATE_TEST_SUITE_P(Query, Golden, ::testing::ValuesIn(golden_files()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param.substr(0, i.param.find('.'));
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
