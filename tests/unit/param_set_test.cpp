// The parameter set: every node's line, typed getters, and one test per
// error, each asserting the message is "FILE:LINE: ..." and names the key.

#include <gtest/gtest.h>

#include <string>

#include "core/scene/params/param_set.h"
#include "spectral/input_error.h"

namespace phosphor {
namespace {

ParamSet parse(const std::string& text) {
  return ParamDocument::parse(text, "test.json").rootObject();
}

// Runs `f`, expecting an InputError at `line` whose message contains `fragment`.
template <typename F>
void expectError(F&& f, int line, const std::string& fragment) {
  try {
    f();
    FAIL() << "no error; expected line " << line << ": " << fragment;
  } catch (const InputError& e) {
    std::string what = e.what();
    std::string prefix = line > 0 ? "test.json:" + std::to_string(line) + ": " : "test.json: ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(e.line(), line) << what;
  }
}

TEST(ParamSet, EveryNodeKnowsItsLineInNestedObjectsAndArrays) {
  ParamSet root = parse(
      "{\n"                      // 1
      "  \"a\": [\n"             // 2
      "    1,\n"                 // 3
      "    [2,\n"                // 4
      "     3]\n"                // 5
      "  ],\n"                   // 6
      "  \"b\": {\n"             // 7
      "    \"c\": \"x\",\n"      // 8
      "    \"d\":\n"             // 9
      "      {\"e\": true}\n"    // 10
      "  },\n"                   // 11
      "  \"f\": 2.5e1, \"g\": null\n"  // 12
      "}\n");
  EXPECT_EQ(root.line(), 1);
  ParamValue a = root.require("a");
  EXPECT_EQ(a.line(), 2);
  EXPECT_EQ(a.at(0).line(), 3);
  EXPECT_EQ(a.at(1).line(), 4);
  EXPECT_EQ(a.at(1).at(0).line(), 4);
  EXPECT_EQ(a.at(1).at(1).line(), 5);
  EXPECT_EQ(a.at(1).at(1).path(), "a[1][1]");
  ParamSet b = root.requireObject("b");
  EXPECT_EQ(b.line(), 7);
  EXPECT_EQ(b.require("c").line(), 8);
  ParamSet d = b.requireObject("d");
  EXPECT_EQ(d.line(), 10);  // the value's '{', not the key's line
  EXPECT_EQ(d.path(), "b.d");
  EXPECT_EQ(d.require("e").line(), 10);
  EXPECT_EQ(root.require("f").line(), 12);
  EXPECT_DOUBLE_EQ(root.require("f").asNumber(), 25.0);
  EXPECT_TRUE(root.require("g").isNull());
  root.finish();
}

TEST(ParamSet, LookaheadAfterANumberAtTheEndOfALineDoesNotShiftItsLine) {
  // The lexer reads the newline after 7 before reporting the number.
  ParamSet root = parse("{\"x\": 7\n,\n\"y\": 8\n\n\n}");
  EXPECT_EQ(root.require("x").line(), 1);
  EXPECT_EQ(root.require("y").line(), 3);
}

TEST(ParamSet, WindowsLineEndingsAndCommentsCountCorrectly) {
  ParamSet root = parse("{\r\n// a comment\r\n\"x\": /* inline */ 1,\r\n\"y\": 2 }");
  EXPECT_EQ(root.require("x").line(), 3);
  EXPECT_EQ(root.require("y").line(), 4);
}

TEST(ParamSet, TypedGettersReturnValuesAndDefaults) {
  ParamSet root = parse(
      R"({"f": 1.5, "i": 64, "i2": 64.0, "b": true, "s": "hi", "v": [1, 2, 3],
          "p": [640, 480], "o": {"k": 1}, "t": "thin_lens"})");
  EXPECT_DOUBLE_EQ(root.getFloat("f", 0.0), 1.5);
  EXPECT_DOUBLE_EQ(root.getFloat("missing", 7.0), 7.0);
  EXPECT_EQ(root.requireInt("i"), 64);
  EXPECT_EQ(root.getInt("i2", 0), 64);
  EXPECT_TRUE(root.getBool("b", false));
  EXPECT_EQ(root.requireString("s"), "hi");
  EXPECT_EQ(root.getString("nope", "dflt"), "dflt");
  EXPECT_EQ(root.requireVec3("v"), Vec3(1, 2, 3));
  EXPECT_EQ(root.getVec3("w", Vec3(4, 5, 6)), Vec3(4, 5, 6));
  EXPECT_EQ(root.getIntPair("p", {0, 0}), (std::array<int, 2>{640, 480}));
  EXPECT_EQ(root.requireObject("o").requireInt("k"), 1);
  EXPECT_FALSE(root.getObject("none").has_value());
  EXPECT_EQ(root.getChoice("t", "pinhole", {"pinhole", "thin_lens"}), "thin_lens");
  EXPECT_EQ(root.keys().size(), 9u);
  root.finish();
}

TEST(ParamSet, UnknownKeyNamesTheKeyItsLineAndTheExpectedKeys) {
  ParamSet root = parse("{\n\"camera\": {\n  \"fov\": 40,\n  \"fvo\": 41\n}\n}");
  ParamSet camera = root.requireObject("camera");
  camera.getFloat("fov", 0);
  camera.getString("type", "pinhole");
  expectError([&] { camera.finish(); }, 4,
              "unknown key 'fvo' in camera (expected one of: fov, type)");
}

TEST(ParamSet, UnknownKeyDeepInsideIsFoundFromTheRoot) {
  ParamSet root = parse("{\"shapes\": [\n {\"radius\": 1},\n {\"radius\": 2,\n  \"colour\": 3}\n]}");
  ParamValue shapes = root.require("shapes");
  for (std::size_t i = 0; i < shapes.size(); ++i) shapes.at(i).asObject().requireFloat("radius");
  expectError([&] { root.finish(); }, 4, "unknown key 'colour' in shapes[1]");
}

TEST(ParamSet, UnknownTopLevelKey) {
  ParamSet root = parse("{\"camera\": {},\n \"lihgts\": []}");
  root.getObject("camera");
  expectError([&] { root.finish(); }, 2, "unknown key 'lihgts' in the top level");
}

TEST(ParamSet, WrongTypeIsReportedAtTheValuesLine) {
  ParamSet root = parse("{\"fov\":\n  \"wide\",\n \"spp\": 6.5, \"on\": 1, \"o\": [1]}");
  expectError([&] { root.getFloat("fov", 1.0); }, 2, "key 'fov' must be a number, found a string");
  expectError([&] { root.getInt("spp", 1); }, 3, "key 'spp' must be an integer, found the number 6.5");
  expectError([&] { root.getBool("on", false); }, 3, "key 'on' must be true or false");
  expectError([&] { root.getObject("o"); }, 3, "key 'o' must be an object, found an array");
  ParamSet big = parse("{\"n\": 3000000000}");
  expectError([&] { big.getInt("n", 0); }, 1, "key 'n' must be an integer from -2147483648 to 2147483647, found 3000000000");
}

TEST(ParamSet, WrongArrayShapesAndElementTypes) {
  ParamSet root = parse("{\"position\": [1, 2],\n \"up\": [0,\n \"1\", 0], \"res\": 5}");
  expectError([&] { root.getVec3("position", Vec3(0)); }, 1,
              "key 'position' must be an array of 3 numbers, found 2 elements");
  expectError([&] { root.getVec3("up", Vec3(0)); }, 3, "'up[1]' must be a number, found a string");
  expectError([&] { root.getIntPair("res", {1, 1}); }, 3,
              "key 'res' must be an array of 2 integers, found the number 5");
}

TEST(ParamSet, MissingRequiredKeyNamesTheObject) {
  ParamSet root = parse("{\n\"camera\": {\n}}");
  expectError([&] { root.requireObject("camera").requireVec3("position"); }, 2,
              "missing required key 'position' in camera");
  expectError([&] { root.requireObject("shapes"); }, 1,
              "missing required key 'shapes' in the top level");
}

TEST(ParamSet, ChoicesAndAlternatives) {
  ParamSet root = parse("{\"type\": \"pinhle\",\n \"flux_lm\": 1,\n \"scale\": 2}");
  expectError([&] { root.getChoice("type", "pinhole", {"pinhole", "thin_lens"}); }, 1,
              "key 'type' must be one of: pinhole, thin_lens (found 'pinhle')");
  expectError([&] { root.findOneOf({"flux_lm", "luminance", "scale"}); }, 3,
              "keys 'flux_lm' and 'scale' in the top level are alternatives");
  expectError([&] { root.requireOneOf({"a", "b"}); }, 1, "the top level needs one of the keys: a, b");
}

TEST(ParamSet, DuplicateKeyIsAnErrorAtItsLine) {
  expectError([] { parse("{\n\"spp\": 1,\n\"max_depth\": 2,\n\"spp\": 3}"); }, 4,
              "duplicate key 'spp' (first given on line 2)");
  expectError([] { parse("{\"a\": {\"x\": 1,\n \"x\": 2}}"); }, 2, "duplicate key 'x'");
}

TEST(ParamSet, SyntaxErrorsNameTheLineAndReadWell) {
  expectError([] { parse("{\n\"a\": 1\n\"b\": 2\n}"); }, 3, "(a missing comma?)");
  expectError([] { parse("{\n\"a\": 1,\n}"); }, 3, "(a trailing comma?)");
  expectError([] { parse("{\"a\": [1, 2,\n]}"); }, 2, "(a trailing comma?)");
  expectError([] { parse("{\n\"a\": tru\n}"); }, 2, "invalid literal");
  expectError([] { parse("{\n\"a\": 1e400}"); }, 2, "number overflow");
  expectError([] { parse("{\n\"a\": [1,\n\n"); }, 2, "unexpected end of input");
  expectError([] { parse("{\"a\": \"unterminated\n}"); }, 1, "invalid JSON in a value");
  expectError([] { parse("{\n a: 1}"); }, 2, "(keys need double quotes)");
  expectError([] { parse("{\"a\": 1}\n{"); }, 2, "invalid JSON in the text after the document's end");
  try {
    parse("{\"a\": 1,}");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
  }
}

TEST(ParamSet, EmptyDocumentAndNonObjectTopLevel) {
  expectError([] { parse("  \n "); }, 0, "empty");
  try {
    parse(" \n");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "test.json: the file is empty (expected a JSON object)");
  }
  expectError([] { parse("\n[1, 2]"); }, 2, "must be a JSON object");
}

TEST(ParamSet, ReadingAMissingFileNamesIt) {
  try {
    ParamDocument::read("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/scene.json: no such file");
  }
}

TEST(ParamSet, ViewsOutliveTheDocument) {
  std::optional<ParamSet> camera;
  {
    ParamDocument doc = ParamDocument::parse("{\"camera\": {\"fov\": 30}}", "test.json");
    camera = doc.rootObject().requireObject("camera");
  }
  EXPECT_DOUBLE_EQ(camera->requireFloat("fov"), 30.0);
}

}  // namespace
}  // namespace phosphor
