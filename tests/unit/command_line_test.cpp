// tools/command_line.h: the checks of a parsed command line. Their messages
// quote what was typed, and must stay one line whatever it holds (the
// command-line fuzzer found a path with a newline in round 2).
#include "command_line.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace phosphor {
namespace {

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

}  // namespace
}  // namespace phosphor
