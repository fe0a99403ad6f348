// The one JSON reading layer (io/json_reader.h, io/file.h): every message
// names the source and the JSON path.
#include "ingest/sim/annotations.h"
#include "io/file.h"
#include "io/json_reader.h"
#include "tests/test_support.h"

namespace fsg::io {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonReader, SyntaxErrorsGiveLineColumnAndThePathReached) {
  EXPECT_EQ(error_of([] { Document::parse("{\"a\": {\"b\": [1,\n 2, tru]}}", "x.json"); }),
            "x.json: not valid JSON: line 2, column 8 (in a.b[2]): syntax error while parsing value - invalid "
            "literal; last read: '2, tru]'");
  EXPECT_EQ(error_of([] { Document::parse("", "x.json"); }), "x.json: not valid JSON: the file is empty");
  EXPECT_EQ(error_of([] { Document::parse("[1, 2", "x.json"); }),
            "x.json: not valid JSON: line 1, column 6 (in [2]): syntax error while parsing array - unexpected end of "
            "input; expected ']'");
}

TEST(JsonReader, NumberOverflowNamesItsPath) {
  EXPECT_EQ(error_of([] { Document::parse(R"({"scenes": [{"nodes": [{"id": 1}, {"score": -1e400}]}]})", "g.json"); }),
            "g.json: scenes[0].nodes[1].score: number -1e400 is out of range (beyond the largest double)");
}

TEST(JsonReader, ValuesCarryTheirPathIntoEveryError) {
  const Document d = Document::parse(
      R"({"n": 9223372036854775808, "f": 1.5, "s": "a\u0000b", "light switch": {"x": [1, "two"]}, "e": ""})", "v.json");
  const Value r = d.root();
  EXPECT_EQ(error_of([&] { r.at("n").integer(1); }), "v.json: n: 9223372036854775808 is outside [1, 9223372036854775807]");
  EXPECT_EQ(error_of([&] { r.at("f").integer(); }), "v.json: f: 1.5 is not an integer");
  EXPECT_EQ(error_of([&] { r.at("s").text(); }), "v.json: s: contains a NUL character");
  EXPECT_EQ(error_of([&] { r.at("light switch").at("x")[1].number(); }), "v.json: [\"light switch\"].x[1]: expected a number");
  EXPECT_EQ(error_of([&] { r.at("missing"); }), "v.json: (document): missing \"missing\"");
  EXPECT_EQ(error_of([&] { r.at("e").nonempty_text(); }), "v.json: e: is empty");
  EXPECT_EQ(error_of([&] { r.at("light switch").at("x").vec3(); }), "v.json: [\"light switch\"].x: expected an array of 3 numbers");
  EXPECT_EQ(r.at("light switch").at("x")[0].integer(0, 5), 1);
  EXPECT_FALSE(r.get("absent").has_value());
}

TEST(JsonReader, FilesThatAreNotFilesAreNamed) {
  test::TempDir tmp;
  EXPECT_EQ(error_of([&] { read_file(tmp.dir().string()); }), "'" + tmp.dir().string() + "' is a directory, not a file");
  EXPECT_EQ(error_of([&] { read_file(tmp.path("nope.json"), "config file"); }),
            "config file '" + tmp.path("nope.json") + "' does not exist");
  test::write_text(tmp.path("a.json"), "{}");
  EXPECT_EQ(read_file(tmp.path("a.json")), "{}");
}

// `fsg synth project --annotations`: the same layer, and a box size bound
// (its ground truth samples the surface every 2 cm: 1e6 m boxes took all memory).
TEST(JsonReader, AnnotationsAreReadThroughTheSameLayer) {
  test::TempDir tmp;
  const std::string f = tmp.path("a.json");
  auto error = [&](const std::string& text) -> std::string {
    test::write_text(f, text);
    try {
      sim::read_annotations(f);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string head = R"({"format": "fsg-annotations", "version": 1, "boxes": [{"id": "a", "label": "door",
      "role": "carrier", "center": [0, 0, 1], "half_extents": )";
  EXPECT_EQ(error(head + "[1e6, 0.1, 0.5]}]}"), f + ": boxes[0].half_extents: must be at most 50 m");
  EXPECT_EQ(error(head + "[1e400, 0.1, 0.5]}]}"),
            f + ": boxes[0].half_extents[0]: number 1e400 is out of range (beyond the largest double)");
  EXPECT_EQ(error(head + "[0.4, 0.1, 0.5]}]}"), "(no error)");
}

}  // namespace
}  // namespace fsg::io
