// Rules every fsg command follows (docs/cli.md): help, "did you mean",
// synopses that show what is optional, one exit-code rule, write errors on
// standard output, --format on read commands.
#include "cli/command.h"
#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>
#include <sys/wait.h>

using fsg::test::run_fsg;
const auto q = fsg::test::quoted;  // 'text' for a shell command line
using fsg::test::TempDir;
using json = nlohmann::json;

namespace {

const std::string kExample = fsg::test::source_path("examples/kitchen-graph.json");

// Two scenes: the kitchen twice, under two names.
std::string two_scene_db(const TempDir& tmp) {
  const std::string db = tmp.path("two.fsg");
  EXPECT_EQ(run_fsg("import " + q(db) + " " + q(kExample) + " --scene a").exit_code, 0);
  EXPECT_EQ(run_fsg("import " + q(db) + " " + q(kExample) + " --scene b").exit_code, 0);
  return db;
}

// `fsg ARGS > /dev/full`: exit code and stderr (stdin: a statement, for the REPL).
fsg::test::CommandResult run_to_dev_full(const std::string& args) {
  return fsg::test::run_shell("\"$FSG\" " + args + " >/dev/full", "count knob\n");
}

}  // namespace

TEST(CliConventions, DidYouMeanForCommandsAndOptions) {
  auto r = run_fsg("qurey x.fsg knob");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg: unknown command 'qurey' (did you mean 'query'?)\n");
  r = run_fsg("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("fsg: unknown command 'frobnicate'\n\nusage: fsg COMMAND", 0), 0u) << r.err;
  r = run_fsg("query x.fsg knob --jsn");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg query: unknown option '--jsn' (did you mean '--json'?)\n");
  r = run_fsg("export x.fsg --fromat=dot");
  EXPECT_EQ(r.err, "fsg export: unknown option '--fromat=dot' (did you mean '--format'?)\n");
  r = run_fsg("export x.fsg --zzzzzz");
  EXPECT_EQ(r.err, "fsg export: unknown option '--zzzzzz' (try --help)\n");
  r = run_fsg("help qurey");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "fsg: unknown command 'qurey' (did you mean 'query'?)\n");
}

TEST(CliConventions, HelpCommandPrintsTheCommandsHelp) {
  for (const fsg::cli::Command& c : fsg::cli::all_commands()) {
    const auto help = run_fsg("help " + c.spec.name);
    EXPECT_EQ(help.exit_code, 0) << c.spec.name;
    EXPECT_EQ(help.out, run_fsg(c.spec.name + " --help").out) << c.spec.name;
    EXPECT_EQ(help.out.rfind("usage: fsg " + c.spec.name, 0), 0u) << help.out;
  }
}

TEST(CliConventions, TopLevelHelpGivesWholeSentences) {
  const auto r = run_fsg("--help");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(run_fsg("help").out, r.out);
  // Each command's entry (its line and the indented lines after it) is a whole sentence.
  std::istringstream lines(r.out);
  std::map<std::string, std::string> entries;
  std::string line, current;
  while (std::getline(lines, line)) {
    if (line.rfind("  ", 0) != 0) {
      current.clear();
      continue;
    }
    if (line[2] != ' ') {
      current = line.substr(2, line.find(' ', 2) - 2);
      entries[current] = line.substr(12);
    } else if (!current.empty()) {
      entries[current] += " " + line.substr(12);
    }
    EXPECT_LE(line.size(), 88u) << line;
  }
  ASSERT_EQ(entries.size(), fsg::cli::all_commands().size()) << r.out;
  for (const auto& [name, text] : entries) EXPECT_EQ(text.back(), '.') << name << ": " << text;
  EXPECT_EQ(entries["import"], "Import graphs into DB (created if missing).");
}

TEST(CliConventions, SynopsesBracketWhatIsOptional) {
  // An option outside brackets in a synopsis must be required (or say when it is).
  const std::regex option("--([a-z][a-z-]*)");
  for (const fsg::cli::Command& c : fsg::cli::all_commands()) {
    const std::string& syn = c.spec.synopsis;
    int depth = 0;
    for (std::size_t i = 0; i < syn.size(); ++i) {
      if (syn[i] == '[') ++depth;
      if (syn[i] == ']') --depth;
      if (syn.compare(i, 2, "--") != 0) continue;
      std::smatch m;
      const std::string rest = syn.substr(i);
      ASSERT_TRUE(std::regex_search(rest, m, option)) << syn;
      const std::string name = m[1];
      const fsg::cli::OptionSpec* spec = nullptr;
      for (const auto& o : c.spec.options)
        if (o.name == name) spec = &o;
      ASSERT_NE(spec, nullptr) << c.spec.name << ": synopsis names --" << name << " but it has no such option";
      if (depth == 0) {
        EXPECT_TRUE(spec->required || spec->help.find("required") != std::string::npos)
            << c.spec.name << ": --" << name << " is shown as required in '" << syn << "'";
      }
      i += 1 + name.size();
    }
  }
  const auto r = run_fsg("export --help");
  EXPECT_EQ(r.out.rfind("usage: fsg export DB [--scene S] [--format json|dot|svg|png|ply] [-o OUT] [--geometry] [--frame scene|world] [--tentative] [--retired]\n", 0),
            0u)
      << r.out;
  const auto eval = run_fsg("eval x.fsg");
  EXPECT_EQ(eval.exit_code, 2);
  EXPECT_EQ(eval.err, "fsg eval: --gt FILE is required (try --help)\n");
}

TEST(CliConventions, ChoosingASceneIsOneRuleExitOne) {
  TempDir tmp;
  const std::string db = two_scene_db(tmp);
  // Several scenes and none chosen: the database decides, so exit 1 (not 2) for every command.
  for (const std::string& cmd : {"export " + q(db), "query " + q(db) + " knob", "eval " + q(db) + " --gt " + q(kExample)}) {
    const auto r = run_fsg(cmd);
    EXPECT_EQ(r.exit_code, 1) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("--scene"), std::string::npos) << cmd << ": " << r.err;
  }
  // A scene that is not there: exit 1 for the option and for `in scene`.
  for (const std::string& cmd : {"export " + q(db) + " --scene nope", "query " + q(db) + " knob --scene nope",
                                 "query " + q(db) + " 'count knob in scene nope'", "stats " + q(db) + " --scene nope"}) {
    const auto r = run_fsg(cmd);
    EXPECT_EQ(r.exit_code, 1) << cmd << ": " << r.out;
    EXPECT_NE(r.err.find("nope"), std::string::npos) << cmd << ": " << r.err;
  }
  auto r = run_fsg("query " + q(db) + " knob --scene nope");
  EXPECT_EQ(r.err, "fsg query: no scene 'nope' in the database (scenes: a, b)\n");
  EXPECT_EQ(r.out, "");
  r = run_fsg("query " + q(db) + " knob");
  EXPECT_EQ(r.err,
            "fsg query: the database holds 2 scenes (a, b); choose one with `in scene \"NAME\"` or --scene NAME\n");
  // Usage errors stay 2.
  EXPECT_EQ(run_fsg("query " + q(db) + " knob --limit -1").exit_code, 2);
  EXPECT_EQ(run_fsg("query " + q(db) + " knob --format yaml").exit_code, 2);
  EXPECT_EQ(run_fsg("query " + q(db) + " knob --json --format csv").exit_code, 2);
  EXPECT_EQ(run_fsg("export " + q(db) + " --format gif").exit_code, 2);
  // A missing database says how to make one.
  r = run_fsg("query " + q(tmp.path("none.fsg")) + " knob");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "fsg query: no database at '" + tmp.path("none.fsg") + "' (make one with `fsg init " +
                       tmp.path("none.fsg") + "`, `fsg import " + tmp.path("none.fsg") + " FILE` or `fsg ingest " +
                       tmp.path("none.fsg") + " SEQ`)\n");
}

TEST(CliConventions, LimitZeroPrintsNoRows) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"' --limit 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "(5 rows)\nnote: showing 0 of 5 rows\n");
  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"' --limit 0 --json");
  const json j = json::parse(r.out);
  EXPECT_EQ(j["rows"].size(), 0u);
  EXPECT_EQ(j["count"], 5);
  r = run_fsg("query " + q(db) + " 'knob <- \"control panel\"'");
  EXPECT_NE(r.out.find("(5 rows)"), std::string::npos);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 7);  // header, 5 rows, count
}

TEST(CliConventions, FormatOnReadCommands) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  auto r = run_fsg("query " + q(db) + " 'knob[2 from right] <- \"control panel\"' --format tsv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "id\texternal_id\tlabel\trole\tcentroid\tbox_min\tbox_max\tscore\tconf\texist\tp\tview_dependent\ttentative\tapproach_front\tapproach_source\treason\tpath\n"
            "19\toven-1-k3\tknob\tunit\t1.800,1.365,0.830\t1.780,1.350,0.810\t1.820,1.380,0.850\t0.900\t0.800\t-\t0.800\tfalse\tfalse\t"
            "0.000,-1.000,0.000\tface of its parent control panel #15\t\t"
            "oven-1-k3 <-0.80 \"rotate to adjust the setting\" oven-1-panel\n");
  // The table's centroid is one whitespace-free field: `cut`/`awk` can take it.
  r = run_fsg("query " + q(db) + " 'knob[2 from right] <- \"control panel\"'");
  std::istringstream rows(r.out);
  std::string header, row, f[6];
  std::getline(rows, header);
  std::getline(rows, row);
  std::istringstream fields(row);
  for (auto& x : f) fields >> x;
  EXPECT_EQ(f[4], "1.800,1.365,0.830") << r.out;
  // A note never goes into CSV.
  r = run_fsg("query " + q(db) + " unicorn --format csv");
  EXPECT_EQ(r.out, "id,external_id,label,role,centroid,box_min,box_max,score,conf,exist,p,view_dependent,tentative,approach_front,approach_source,reason,path\n");
  EXPECT_EQ(r.err, "note: term 'unicorn' matched no node in scene 'demo_kitchen'\n");
  r = run_fsg("scenes " + q(db) + " --format csv");
  EXPECT_EQ(r.out, "id,name,nodes,active,tentative,retired,edges,source\n"
                   "1,demo_kitchen,38,38,0,0,30,hand-made example (examples/make_kitchen_graph.py)\n");
  r = run_fsg("scenes " + q(db));
  EXPECT_EQ(r.out,
            "id  name          nodes  active  tentative  retired  edges  source\n"
            "1   demo_kitchen  38     38      0          0        30     hand-made example (examples/make_kitchen_graph.py)\n");
  EXPECT_EQ(json::parse(run_fsg("scenes " + q(db) + " --format json").out)[0]["name"], "demo_kitchen");
}

TEST(CliConventions, WriteErrorsOnStandardOutputExitOne) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const std::string seq = fsg::test::source_path("examples/kitchen-sequence");
  // Each of these writes more or less than a stdio buffer: both must be caught.
  for (const std::string& cmd :
       {"export " + q(db), "export " + q(db) + " --format dot", "query " + q(db) + " knob", "query " + q(db) + " 'count knob'",
        "query " + q(db) + " knob --json", "scenes " + q(db) + " --json", "scenes " + q(db), "stats " + q(db),
        "show " + q(db) + " 3", "validate " + q(seq), std::string("label sim knob handle"), std::string("--help"),
        std::string("help query"), "repl " + q(db)}) {
    const auto r = run_to_dev_full(cmd);
    EXPECT_EQ(r.exit_code, 1) << cmd;
    EXPECT_NE(r.err.find(": cannot write standard output: No space left on device\n"), std::string::npos)
        << cmd << ": " << r.err;
  }
}

TEST(CliConventions, ValidateJson) {
  const std::string seq = fsg::test::source_path("examples/kitchen-sequence");
  auto r = run_fsg("validate " + q(seq) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["frames"], 24);
  EXPECT_EQ(j["width"], 256);
  EXPECT_EQ(j["height"], 192);
  EXPECT_EQ(j["format"], "fsg-sequence");
  EXPECT_EQ(j["problems"], json::array());
  TempDir tmp;
  r = run_fsg("validate " + q(tmp.path("nothing")) + " --json");
  EXPECT_EQ(r.exit_code, 1);
  j = json::parse(r.out);
  EXPECT_EQ(j["ok"], false);
  ASSERT_EQ(j["problems"].size(), 1u);
  EXPECT_NE(j["problems"][0].get<std::string>().find("nothing"), std::string::npos) << r.out;
}

TEST(CliConventions, EvalJsonRatesAreAllPercent) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = run_fsg("eval " + q(db) + " --gt " + q(kExample) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["nodes"]["overall"]["recall_percent"], 100.0);
  EXPECT_EQ(j["triplets"]["overall"]["recall_percent"], 100.0);
  EXPECT_EQ(j["diagnostics"]["wrong_parent_percent"], 0.0);
  // No rate without its unit in the key.
  const std::string text = j.dump();
  EXPECT_EQ(text.find("\"recall\""), std::string::npos);
  EXPECT_EQ(text.find("_rate\""), std::string::npos);
}

TEST(CliConventions, MissingWordNetIsSaidOnce) {
  TempDir tmp;
  const std::string db = fsg::test::import_kitchen(tmp);
  const auto r = fsg::test::run_shell("FSG_WORDNET_DIR=" + q(tmp.path("nowhere")) + " \"$FSG\" query " + q(db) +
                                      " 'count knob'");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "fsg: warning: WordNet not loaded (cannot read " + tmp.path("nowhere") +
                       "/index.noun); label similarity uses the lexical fallback (docs/labels.md)\n");
}
