// Golden tests written in the query language itself: tests/query/golden/*.fsgq.
//
// File format:
//   @db kitchen                      the bundled examples/kitchen-graph.json, or
//   @db scenefun3d 420683 469011     SceneFun3D scenes from ../shared (skipped when absent)
//   -- a comment
//   > QUERY                          one statement (run through fsg::ql::Connection)
//   >> MORE                          continues the statement on a new line
//   expected output lines            (format_compact: rows, count, plan, notes, errors)
//   (a blank line ends the case)
// Set FSG_GOLDEN_UPDATE=1 to print the actual outputs instead of comparing.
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
  std::string query, expected;
};

struct GoldenFile {
  std::vector<std::string> db;  // "kitchen" or "scenefun3d" + scene ids
  std::vector<Case> cases;
};

GoldenFile read_golden(const std::string& path) {
  GoldenFile g;
  std::ifstream in(path);
  std::string line;
  int no = 0;
  Case* cur = nullptr;
  while (std::getline(in, line)) {
    ++no;
    if (line.rfind("@db ", 0) == 0) {
      std::istringstream w(line.substr(4));
      for (std::string s; w >> s;) g.db.push_back(s);
    } else if (line.rfind(">> ", 0) == 0 && cur && cur->expected.empty()) {
      cur->query += "\n" + line.substr(3);
    } else if (line.rfind("> ", 0) == 0) {
      g.cases.push_back({no, line.substr(2), ""});
      cur = &g.cases.back();
    } else if (line.empty()) {
      cur = nullptr;
    } else if (cur) {
      cur->expected += line + "\n";
    }
  }
  return g;
}

std::string build_db(const GoldenFile& g, const fsg::test::TempDir& tmp) {
  const std::string db = tmp.path("golden.fsg");
  fsg::OpenOptions o;
  o.mode = fsg::OpenOptions::Mode::Create;
  fsg::Store store = fsg::Store::open(db, o);
  if (g.db.at(0) == "kitchen") {
    for (const fsg::SceneGraph& sg : fsg::read_graph_json_file(fsg::test::source_path("examples/kitchen-graph.json")))
      store.write_scene_graph(sg);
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
  const std::string path = fsg::test::source_path("tests/query/golden/" + GetParam());
  const GoldenFile g = read_golden(path);
  ASSERT_FALSE(g.db.empty()) << path << ": no @db line";
  ASSERT_FALSE(g.cases.empty()) << path << ": no cases";
  if (g.db[0] == "scenefun3d") {
    FSG_REQUIRE_SHARED(dir, "scenefun3d-graphs");
    (void)dir;
  }
  fsg::test::TempDir tmp;
  const std::string db = build_db(g, tmp);
  const fsg::ql::Database database = fsg::ql::Database::open(db);
  ASSERT_TRUE(database.ok()) << database.error();
  fsg::ql::Connection conn = database.connect();
  const bool update = std::getenv("FSG_GOLDEN_UPDATE") != nullptr;
  for (const Case& c : g.cases) {
    const std::string actual = trim_lines(fsg::ql::format_compact(conn.execute(c.query)));
    if (update) {
      std::string shown = c.query;
      for (std::size_t p = shown.find('\n'); p != std::string::npos; p = shown.find('\n', p + 4))
        shown.replace(p, 1, "\n>> ");
      std::cout << "> " << shown << "\n" << actual << "\n";
      continue;
    }
    EXPECT_EQ(actual, c.expected) << GetParam() << ":" << c.line << ": > " << c.query;
  }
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
