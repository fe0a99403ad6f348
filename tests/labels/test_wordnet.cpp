// WordNet parsing and Wu-Palmer, on a hand-made dictionary (exact values by
// hand) and on the installed WordNet 3.0 (values checked against the files).
#include "engine/labels/label_files.h"
#include "engine/labels/wordnet.h"
#include "engine/labels/wordnet_relatedness.h"
#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace fsg {
namespace {

struct MiniSynset {
  std::string key;
  int lexfile;
  std::vector<std::string> words;
  std::vector<std::string> hypernyms;  // keys
  std::string gloss;
};

// Builds data.noun and index.noun text in the wndb format. Offsets are fixed
// width, so a first pass with zeros gives every line's byte offset.
struct MiniWordNet {
  std::string index, data;
  std::map<std::string, std::uint32_t> offset;

  explicit MiniWordNet(const std::vector<MiniSynset>& synsets) {
    const std::string header = "  1 This software and database is a test copy\n";
    for (int pass = 0; pass < 2; ++pass) {
      data = header;
      for (const MiniSynset& s : synsets) {
        if (pass == 0) offset[s.key] = static_cast<std::uint32_t>(data.size());
        char buf[64];
        std::snprintf(buf, sizeof buf, "%08u %02d n %02zx", offset[s.key], s.lexfile, s.words.size());
        std::string line = buf;
        for (const auto& w : s.words) line += " " + w + " 0";
        std::snprintf(buf, sizeof buf, " %03zu", s.hypernyms.size());
        line += buf;
        for (const auto& h : s.hypernyms) {
          std::snprintf(buf, sizeof buf, " @ %08u n 0000", offset[h]);
          line += buf;
        }
        data += line + " | " + s.gloss + "  \n";
      }
    }
    // index.noun: one line per lemma, senses in the order the synsets list them.
    std::map<std::string, std::vector<std::uint32_t>> senses;
    for (const MiniSynset& s : synsets)
      for (const auto& w : s.words) senses[w].push_back(offset[s.key]);
    index = header;
    for (const auto& [lemma, offs] : senses) {
      index += lemma + " n " + std::to_string(offs.size()) + " 1 @ " + std::to_string(offs.size()) + " 0";
      for (const auto o : offs) {
        char buf[16];
        std::snprintf(buf, sizeof buf, " %08u", o);
        index += buf;
      }
      index += "  \n";
    }
  }
};

// entity(1) <- artifact(2) <- furniture(3) <- {cabinet(4), table(4)}
//                          <- handle(3) <- knob(4);  cupboard(3) defined as "a ... cabinet".
const std::vector<MiniSynset> kMini = {
    {"entity", 3, {"entity"}, {}, "that which is perceived to have its own distinct existence"},
    {"artifact", 6, {"artifact"}, {"entity"}, "a man-made object"},
    {"furniture", 6, {"furniture"}, {"artifact"}, "furnishings that make a room ready for occupancy"},
    {"cabinet", 6, {"cabinet"}, {"furniture"}, "a piece of furniture resembling a cupboard"},
    {"table", 6, {"table"}, {"furniture"}, "a piece of furniture with a flat top"},
    {"handle", 6, {"handle", "grip"}, {"artifact"}, "the appendage to an object that is designed to be held"},
    {"knob", 6, {"knob"}, {"handle"}, "a round handle"},
    {"knob_person", 18, {"knob"}, {"entity"}, "a person regarded as silly"},
    {"cupboard", 6, {"cupboard"}, {"artifact"}, "a small room (or recess) or cabinet used for storage space; \"a big one\""},
    {"man", 18, {"man"}, {"entity"}, "an adult person who is male"},
    {"mouse", 5, {"mouse"}, {"entity"}, "a small rodent"},
};

WordNetNouns mini_wordnet(MiniWordNet& m, std::string exc = "mice mouse\n") {
  return WordNetNouns(m.index, m.data, std::move(exc));
}

TEST(WordNetMini, LooksUpSensesInOrder) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  EXPECT_EQ(wn.lemma_count(), 11u);
  EXPECT_EQ(wn.senses("knob"), (std::vector<std::uint32_t>{m.offset["knob"], m.offset["knob_person"]}));
  EXPECT_EQ(wn.senses("grip"), std::vector<std::uint32_t>{m.offset["handle"]});
  EXPECT_TRUE(wn.senses("knobs").empty());
  EXPECT_TRUE(wn.senses("").empty());
  EXPECT_TRUE(wn.senses("zzz").empty());
}

TEST(WordNetMini, UnsortedIndexIsSortedAtLoad) {
  MiniWordNet m(kMini);
  // Reverse the entry lines (keep the header first).
  std::vector<std::string> lines;
  std::string header, line;
  std::istringstream in(m.index);
  std::getline(in, header);
  while (std::getline(in, line)) lines.insert(lines.begin(), line);
  std::string reversed = header + "\n";
  for (const auto& l : lines) reversed += l + "\n";
  ASSERT_NE(reversed, m.index);
  const WordNetNouns wn(reversed, m.data, "");
  EXPECT_EQ(wn.senses("cabinet"), std::vector<std::uint32_t>{m.offset["cabinet"]});
  EXPECT_EQ(wn.senses("artifact"), std::vector<std::uint32_t>{m.offset["artifact"]});
  EXPECT_EQ(wn.senses("table"), std::vector<std::uint32_t>{m.offset["table"]});
}

TEST(WordNetMini, LoaderReadsADirectoryAndNounExcIsOptional) {
  MiniWordNet m(kMini);
  test::TempDir dir;
  test::write_text(dir.path("index.noun"), m.index);
  test::write_text(dir.path("data.noun"), m.data);
  auto wn = load_wordnet(dir.dir().string());
  EXPECT_EQ(wn->morphy("knobs"), "knob");
  EXPECT_EQ(wn->morphy("mice"), "");  // no noun.exc: rules only
  test::write_text(dir.path("noun.exc"), "mice mouse\n");
  wn = load_wordnet(dir.dir().string());
  EXPECT_EQ(wn->morphy("mice"), "mouse");
}

TEST(WordNetMini, ParsesSynsets) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  const auto& s = wn.synset(m.offset["handle"]);
  EXPECT_EQ(s.lexfile, 6);
  EXPECT_EQ(s.words, (std::vector<std::string>{"handle", "grip"}));
  EXPECT_EQ(s.hypernyms, std::vector<std::uint32_t>{m.offset["artifact"]});
  EXPECT_EQ(s.gloss, "the appendage to an object that is designed to be held");
  EXPECT_EQ(wn.synset_name(m.offset["knob_person"]), "knob.n.02");
}

TEST(WordNetMini, BadOffsetNamesTheByte) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  const std::uint32_t inside = m.offset["table"] + 3;
  try {
    wn.synset(inside);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "data.noun: synset at byte offset " + std::to_string(inside) + ": no line starts there");
  }
  EXPECT_THROW(wn.synset(999999), std::runtime_error);
}

TEST(WordNetMini, RejectsTextThatIsNotWordNet) {
  try {
    WordNetNouns("  header only\n", "x", "");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index.noun: no entries");
  }
  try {
    WordNetNouns("cabinet n 1 0 1 0 00000000\n", "hello world\n", "");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "data.noun: synset at byte offset 0: offset field does not match");
  }
}

TEST(WordNetMini, MorphyUsesExceptionsThenRules) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  EXPECT_EQ(wn.morphy("knobs"), "knob");
  EXPECT_EQ(wn.morphy("men"), "man");
  EXPECT_EQ(wn.morphy("mice"), "mouse");
  EXPECT_EQ(wn.morphy("cabinet"), "cabinet");
  EXPECT_EQ(wn.morphy("tables"), "table");
  EXPECT_EQ(wn.morphy("chairs"), "");
}

TEST(WordNetMini, DepthAndWuPalmerByHand) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  EXPECT_EQ(wn.depth(m.offset["entity"]), 1);
  EXPECT_EQ(wn.depth(m.offset["cabinet"]), 4);
  std::uint32_t lcs = 0;
  // siblings under furniture (depth 3): 2*3 / (1 + 1 + 2*3)
  EXPECT_DOUBLE_EQ(wn.wu_palmer(m.offset["cabinet"], m.offset["table"], &lcs), 6.0 / 8.0);
  EXPECT_EQ(lcs, m.offset["furniture"]);
  // knob under handle (depth 3): 2*3 / (1 + 0 + 6)
  EXPECT_DOUBLE_EQ(wn.wu_palmer(m.offset["knob"], m.offset["handle"]), 6.0 / 7.0);
  // cabinet and handle meet at artifact (depth 2): 4 / (2 + 1 + 4)
  EXPECT_DOUBLE_EQ(wn.wu_palmer(m.offset["cabinet"], m.offset["handle"]), 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(wn.wu_palmer(m.offset["table"], m.offset["table"]), 1.0);
  EXPECT_TRUE(wn.is_ancestor(m.offset["artifact"], m.offset["knob"]));
  EXPECT_FALSE(wn.is_ancestor(m.offset["knob"], m.offset["artifact"]));
}

TEST(WordNetMini, DefinitionGenus) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  EXPECT_EQ(definition_genus(wn, m.offset["cupboard"]), (std::vector<std::string>{"small", "room", "or", "cabinet"}));
  EXPECT_EQ(definition_genus(wn, m.offset["cabinet"]), std::vector<std::string>{"furniture"});  // "a piece of furniture"
  EXPECT_EQ(definition_genus(wn, m.offset["knob"]), (std::vector<std::string>{"round", "handle"}));
}

TEST(WordNetMini, ConceptSimilarityTiers) {
  MiniWordNet m(kMini);
  const WordNetNouns wn = mini_wordnet(m);
  EXPECT_DOUBLE_EQ(concept_similarity(wn, "handle", "grip").score, 1.0);  // one synset
  EXPECT_DOUBLE_EQ(concept_similarity(wn, "cabinet", "table").score, 0.8 * 6.0 / 8.0);
  // knob: "a round handle": the definition link (0.8 x 1) beats 0.8 x wu-palmer 6/7.
  EXPECT_DOUBLE_EQ(concept_similarity(wn, "knob", "handle").score, 0.8);
  // cupboard: wu-palmer via artifact 4/7 * 0.8, but its definition names cabinet: 0.8.
  EXPECT_DOUBLE_EQ(concept_similarity(wn, "cupboard", "cabinet").score, 0.8);
  EXPECT_DOUBLE_EQ(concept_similarity(wn, "cabinet", "cupboard").score, 0.8);
}

TEST(WordNetReal, LoadsAndAgreesWithTheFiles) {
  std::shared_ptr<const WordNetNouns> wn;
  try {
    wn = load_wordnet(default_wordnet_dir());
  } catch (const std::exception& e) {
    GTEST_SKIP() << "WordNet not installed: " << e.what();
  }
  EXPECT_EQ(wn->lemma_count(), 117798u);  // WordNet 3.0 noun lemmas
  EXPECT_EQ(wn->senses("chest_of_drawers"), std::vector<std::uint32_t>{3015254});
  EXPECT_EQ(wn->senses("handle"), std::vector<std::uint32_t>{3485997});
  EXPECT_EQ(wn->depth(1740), 1);  // entity.n.01
  EXPECT_EQ(wn->depth(3485997), 6);
  EXPECT_EQ(wn->synset_name(3015254), "chest_of_drawers.n.01");
  std::uint32_t lcs = 0;
  // stove.n.01 and oven.n.01 are children of kitchen_appliance.n.01 (depth 11).
  EXPECT_DOUBLE_EQ(wn->wu_palmer(4330340, 3862676, &lcs), 22.0 / 24.0);
  EXPECT_EQ(wn->synset_name(lcs), "kitchen_appliance.n.01");
  // knob.n.02 "a round handle" is a direct hyponym of handle.n.01 (depth 6).
  EXPECT_DOUBLE_EQ(wn->wu_palmer(3485997, 3626014), 12.0 / 13.0);
  EXPECT_EQ(wn->morphy("shelves"), "shelf");
  EXPECT_EQ(wn->morphy("drawers"), "drawers");  // WordNet's own answer: the underwear
  EXPECT_EQ(wn->base_form("drawers"), "drawer");
  EXPECT_EQ(wn->base_form("drawer"), "");
  EXPECT_EQ(wn->morphy("remote_controls"), "remote_control");
}

// load_wordnet maps the files instead of reading them into strings: every
// answer must be the one the same text read into strings gives. Every 10th
// lemma's senses, morphy and base form (across the whole file: the first and
// last pages of the mapping included); every 100th lemma's synsets in full,
// their depths and the Wu-Palmer score to the previous one.
TEST(WordNetReal, MappedFilesAnswerAsTheTextReadIntoStrings) {
  const std::string dir = default_wordnet_dir();
  std::shared_ptr<const WordNetNouns> mapped;
  try {
    mapped = load_wordnet(dir);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "WordNet not installed: " << e.what();
  }
  const std::string index = test::read_text(dir + "/index.noun");
  const WordNetNouns read(index, test::read_text(dir + "/data.noun"), test::read_text(dir + "/noun.exc"));
  ASSERT_EQ(mapped->lemma_count(), read.lemma_count());
  std::istringstream lines(index);
  std::string line;
  std::size_t lemmas = 0, synsets = 0;
  std::uint32_t previous = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == ' ') continue;  // the licence header
    const std::size_t nth = lemmas++;
    if (nth % 10 != 0 && nth != 117797) continue;
    const std::string lemma = line.substr(0, line.find(' '));
    const std::string plural = lemma + "s";
    ASSERT_EQ(mapped->senses(lemma), read.senses(lemma)) << lemma;
    ASSERT_EQ(mapped->morphy(plural), read.morphy(plural)) << plural;
    ASSERT_EQ(mapped->base_form(lemma), read.base_form(lemma)) << lemma;
    if (nth % 100 != 0) continue;
    for (const std::uint32_t off : read.senses(lemma)) {
      const auto& a = mapped->synset(off);
      const auto& b = read.synset(off);
      ASSERT_EQ(a.lexfile, b.lexfile);
      ASSERT_EQ(a.words, b.words);
      ASSERT_EQ(a.hypernyms, b.hypernyms);
      ASSERT_EQ(a.gloss, b.gloss);
      ASSERT_EQ(mapped->depth(off), read.depth(off));
      ASSERT_EQ(mapped->synset_name(off), read.synset_name(off));
      if (previous != 0) ASSERT_EQ(mapped->wu_palmer(previous, off), read.wu_palmer(previous, off));
      previous = off;
      ++synsets;
    }
  }
  EXPECT_EQ(lemmas, 117798u);
  EXPECT_GT(synsets, 1000u);
}

// What the mapping could get wrong at the edges: a directory where a file
// should be, an empty file, and the object outliving the loader's handles.
TEST(WordNetMini, LoaderRefusesADirectoryAndAnEmptyDataFile) {
  MiniWordNet m(kMini);
  test::TempDir dir;
  test::write_text(dir.path("index.noun"), m.index);
  std::filesystem::create_directory(dir.path("data.noun"));
  try {
    load_wordnet(dir.dir().string());
    FAIL() << "a directory named data.noun was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read " + dir.path("data.noun"));
  }
  std::filesystem::remove(dir.path("data.noun"));
  test::write_text(dir.path("data.noun"), "");
  try {
    load_wordnet(dir.dir().string());
    FAIL() << "an empty data.noun was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir.dir().string() + "/data.noun: no synsets");
  }
  test::write_text(dir.path("data.noun"), m.data);
  test::write_text(dir.path("noun.exc"), "");  // empty: mapped as no text, rules only
  auto wn = load_wordnet(dir.dir().string());
  for (const char* f : {"index.noun", "data.noun", "noun.exc"})
    std::filesystem::remove(dir.path(f));  // the mapping outlives the files' names
  EXPECT_EQ(wn->morphy("knobs"), "knob");
  EXPECT_EQ(wn->morphy("mice"), "");
  EXPECT_EQ(wn->synset(m.offset["cupboard"]).gloss, kMini[8].gloss);
}

TEST(WordNetReal, MissingDirectoryNamesTheFile) {
  try {
    load_wordnet("/nonexistent-wordnet");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot read /nonexistent-wordnet/index.noun");
  }
}

}  // namespace
}  // namespace fsg
