// tools/command_line.h: the checks of a parsed command line. Their messages
// quote what was typed, and must stay one line whatever it holds (the
// command-line fuzzer found a path with a newline in round 2).
#include "command_line.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/temp_folder.h"

namespace phosphor {
namespace {

using testing_support::TempFolder;

// The runtime_error checkFlags throws for these words after "phosphor", or
// "" when they pass.
std::string flagError(std::vector<std::string> words) {
  words.insert(words.begin(), "phosphor");
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  CommandLine cli;
  cli.parse(static_cast<int>(argv.size()), argv.data());
  try {
    cli.checkFlags();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLineTest, ControlCharactersInAPathAreEscaped) {
  std::string message = flagError({"render", "scene.json", "-o", "out\nput.txt"});
  EXPECT_EQ(message, "-o out\\nput.txt: name an .exr image (or a .png for the preview alone)");
  message = flagError({"render", "scene.json", "-o", "a.exr", "--preview", "p\r\x1b.jpg"});
  EXPECT_EQ(message, "--preview p\\r\\x1b.jpg: name a .png image");
}

TEST(CommandLineTest, AFlagThatWouldBeIgnoredIsAnError) {
  EXPECT_EQ(flagError({"render", "scene.json", "-o", "a.exr", "--exposure", "1"}),
            "--exposure is for the preview: give --preview too (or -o a .png)");
  EXPECT_EQ(flagError({"render", "scene.json", "-o", "a.png", "--exposure", "1"}), "");
}

// Runs `phosphor WORDS...` and returns its exit code.
int run(std::vector<std::string> words) {
  words.insert(words.begin(), "phosphor");
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  CommandLine cli;
  cli.parse(static_cast<int>(argv.size()), argv.data());
  return cli.run();
}

// Round 1's `measure` dropped the scene's render.dispersion, which `render`
// honoured: the settings went through each command by hand. Now both take
// them from one place (settings_flags.h, integrators/job/render_job.h); the
// sensors' report records what they ran with.
TEST(CommandLineTest, MeasureHonoursEveryRenderSettingOfTheScene) {
  TempFolder dir;
  const std::string scene = (dir.path() / "scene.json").string();
  std::ofstream(scene) << R"({
    "camera": {"position": [0, 1, 4], "look_at": [0, 1, 0], "resolution": [8, 8]},
    "render": {"max_depth": 3, "seed": 11, "wavelengths": "cmis", "cmis_epsilon": 0.25, "dispersion": "terminate",
               "integrator": "reuse", "reuse_block": 2},
    "shapes": [{"type": "rectangle", "width": 1, "height": 1,
                "transform": [{"rotate": {"axis": [1, 0, 0], "angle": 90}}, {"translate": [0, 2, 0]}],
                "emission": {"spectrum": "FL11", "luminance": 100}}],
    "sensors": {"spp": 16, "points": [{"name": "p", "position": [0, 1, 0], "normal": [0, 1, 0]}]}})";
  auto measured = [&](std::vector<std::string> flags) {
    const std::string out = (dir.path() / "out.json").string();
    std::vector<std::string> words{"measure", scene, "-o", out, "-q"};
    words.insert(words.end(), flags.begin(), flags.end());
    EXPECT_EQ(run(words), 0);
    return nlohmann::json::parse(std::ifstream(out));
  };
  nlohmann::json j = measured({});
  EXPECT_EQ(j["seed"], 11);
  EXPECT_EQ(j["wavelengths"], "cmis");
  EXPECT_EQ(j["settings"]["maxDepth"], "3");
  EXPECT_EQ(j["settings"]["dispersion"], "terminate");
  EXPECT_EQ(j["settings"]["cmisEpsilon"], "0.25");
  EXPECT_EQ(j["settings"]["technique"], "mis");
  // The flags override the scene through the same names and ranges.
  j = measured({"--seed", "4", "--max-depth", "2", "--wavelengths", "hero", "--dispersion", "mis", "--technique", "nee"});
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["wavelengths"], "hero");
  EXPECT_EQ(j["settings"]["maxDepth"], "2");
  EXPECT_EQ(j["settings"]["dispersion"], "mis");
  EXPECT_EQ(j["settings"]["technique"], "nee");
}

}  // namespace
}  // namespace phosphor
