// Hostile inputs (issue 15): the bounded reader of regular files, the JSON
// nesting limit and iterative tree destruction, and the record of a scene's
// inputs that resume, merge and batch reruns compare.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "core/scene/params/param_node.h"
#include "core/scene/params/param_set.h"
#include "core/scene/scene_inputs.h"
#include "core/scene/scene_parser.h"
#include "spectral/input_error.h"
#include "spectral/input_files.h"
#include "support/builtin_catalog.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("phosphor-hostile-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFiles, ReadsARegularFileWhole) {
  TempDir dir;
  writeFile(dir.path / "a.txt", "hello\nworld");
  EXPECT_EQ(readInputFile(dir.path / "a.txt", "text", 100), "hello\nworld");
}

TEST(InputFiles, RefusesAFifoWithoutBlocking) {
  TempDir dir;
  fs::path fifo = dir.path / "scene.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto start = std::chrono::steady_clock::now();
  std::string what = errorOf([&] { readInputFile(fifo, "scene file", kMaxJsonBytes); });
  EXPECT_NE(what.find("scene.json: is a FIFO (named pipe), not a regular file"), std::string::npos) << what;
  EXPECT_NE(errorOf([&] { hashInputFile(fifo, "scene file", kMaxJsonBytes); }), "");
  EXPECT_NE(errorOf([&] { requireInputFile(fifo, "image", kMaxImageBytes); }), "");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(InputFiles, RefusesDevicesAndDirectories) {
  EXPECT_EQ(errorOf([] { readInputFile("/dev/zero", "scene file", kMaxJsonBytes); }),
            "/dev/zero: is a device, not a regular file");
  TempDir dir;
  EXPECT_NE(errorOf([&] { readInputFile(dir.path, "scene file", kMaxJsonBytes); }).find("is a directory"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readInputFile(dir.path / "none.json", "scene file", kMaxJsonBytes); }).find("no such file"),
            std::string::npos);
}

TEST(InputFiles, RefusesAFileBeyondItsLimitNamingTheLimit) {
  TempDir dir;
  writeFile(dir.path / "big.csv", std::string((2u << 20) + 1, 'x'));
  std::string what = errorOf([&] { readInputFile(dir.path / "big.csv", "spectrum file", 2u << 20); });
  EXPECT_NE(what.find("big.csv: is larger than the 2 MiB limit for a spectrum file"), std::string::npos) << what;
}

TEST(InputFiles, RefusesAnImageTooLargeToDecode) {
  EXPECT_NE(errorOf([] { requireImageSize("x.exr", 100000, 100000, 4); }).find("x.exr: 100000x100000 pixels"),
            std::string::npos);
  EXPECT_NE(errorOf([] { requireImageSize("x.exr", 1ll << 40, 1ll << 40, 1ll << 40); }), "");  // no wrap
  EXPECT_EQ(errorOf([] { requireImageSize("x.exr", 4096, 4096, 40); }), "");
}

TEST(InputFiles, HashIsFnv1a64OfTheBytes) {
  EXPECT_EQ(hashHex(fnv1a64("")), "cbf29ce484222325");  // the FNV-1a 64 offset basis
  EXPECT_EQ(hashHex(fnv1a64("a")), "af63dc4c8601ec8c");  // the published test vector
  TempDir dir;
  writeFile(dir.path / "a.txt", "a");
  EXPECT_EQ(hashInputFile(dir.path / "a.txt", "text", 10), fnv1a64("a"));
}

TEST(ParamNesting, SixtyFourLevelsAreReadSixtyFiveAreAnErrorAtTheirLine) {
  std::string ok = std::string(63, '[') + "1" + std::string(63, ']');
  EXPECT_NO_THROW(ParamDocument::parse("{\"a\": " + ok + "}", "t.json"));
  std::string deep = "{\n\"a\":\n" + std::string(64, '[') + "1" + std::string(64, ']') + "}";
  EXPECT_EQ(errorOf([&] { ParamDocument::parse(deep, "t.json"); }),
            "t.json:3: objects and arrays nest deeper than 64 levels");
}

TEST(ParamNesting, AMillionNestedArraysAreAnErrorNotACrash) {
  std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  EXPECT_NE(errorOf([&] { ParamDocument::parse(deep, "t.json"); }).find("nest deeper than 64"), std::string::npos);
}

TEST(ParamNesting, DestroyingAMillionLevelTreeDoesNotRecurse) {
  // Built by hand, past the parser's limit: a recursive destructor would
  // overflow the stack here.
  auto root = std::make_unique<ParamNode>();
  ParamNode* node = root.get();
  for (int i = 0; i < 1000000; ++i) {
    node->kind = i % 2 ? ParamKind::kArray : ParamKind::kObject;
    if (i % 2) {
      node = &node->elements.emplace_back();
    } else {
      node->members.emplace_back();
      node = &node->members.back().value;
    }
  }
  root.reset();
  SUCCEED();
}

TEST(SceneInputs, ListTheSceneAndEveryFileItReadsAndNameTheOneThatChanged) {
  TempDir dir;
  writeFile(dir.path / "lamp.csv", "wavelength_nm,value\n380,1\n780,1\n");
  const std::string scene =
      "{\"camera\": {\"position\": [0, 1, 4], \"look_at\": [0, 1, 0], \"resolution\": [4, 4]},\n"
      " \"shapes\": [{\"type\": \"rectangle\", \"emission\": {\"spectrum\": \"lamp.csv\", \"flux_lm\": 100}},\n"
      "            {\"type\": \"rectangle\", \"emission\": {\"spectrum\": \"lamp.csv\", \"flux_lm\": 50}}]}\n";
  writeFile(dir.path / "s.json", scene);
  SceneDescription desc = parseSceneFile(dir.path / "s.json", test::builtinCatalog());
  ASSERT_EQ(desc.inputFiles.size(), 2u);  // the CSV once
  EXPECT_EQ(desc.inputFiles[0].filename(), "s.json");
  EXPECT_EQ(desc.inputFiles[1].filename(), "lamp.csv");
  InputHashes before = hashSceneInputs(desc);
  EXPECT_EQ(decodeInputHashes(encodeInputHashes(before)), before);
  EXPECT_EQ(describeInputChange(before, before), "");

  writeFile(dir.path / "lamp.csv", "wavelength_nm,value\n380,1\n780,2\n");
  InputHashes after = hashSceneInputs(desc);
  std::string change = describeInputChange(before, after);
  EXPECT_NE(change.find("lamp.csv differs (content hash " + before[1].hash + " then, " + after[1].hash + " now)"),
            std::string::npos) << change;
  EXPECT_NE(combinedInputHash(before), combinedInputHash(after));
  InputHashes fewer(after.begin(), after.begin() + 1);
  EXPECT_NE(describeInputChange(after, fewer).find("lamp.csv is read then but not now"), std::string::npos);
  EXPECT_NE(describeInputChange(encodeInputHashes(after), "").find("no content hashes"), std::string::npos);
  EXPECT_NE(describeInputChange("", encodeInputHashes(after)).find("no content hashes"), std::string::npos);
}

}  // namespace
}  // namespace phosphor
