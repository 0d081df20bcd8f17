// libFuzzer target: the command line. The input is split at NUL bytes into
// the words after "phosphor"; they are parsed (CLI11, every subcommand and
// option of tools/command_line.h) and the values checked as each command
// checks them before touching a file (ranges shared with the scene rules,
// the outputs' extensions), but never run. A bad command line must be a
// CLI11 ParseError whose message (CommandLine::message) is one non-empty
// line, or a std::runtime_error of one line; anything else thrown, a crash
// or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_line.h"
#include "fuzz_expect.h"

namespace {

void expectOneLine(const std::string& message, const char* what) {
  phosphor::fuzz::expect(!message.empty() && message.find('\n') == std::string::npos &&
                             message.find('\r') == std::string::npos,
                         what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> words(1, "phosphor");
  words.emplace_back();
  for (std::size_t i = 0; i < size && words.size() <= 64; ++i) {
    if (data[i] == 0) words.emplace_back();
    else words.back() += static_cast<char>(data[i]);
  }
  std::vector<const char*> argv;
  for (const std::string& w : words) argv.push_back(w.c_str());
  phosphor::CommandLine cli;
  try {
    cli.parse(static_cast<int>(argv.size()), argv.data());
    cli.checkFlags();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != static_cast<int>(CLI::ExitCodes::Success))  // not --help, --version
      expectOneLine(cli.message(e), "a command-line error is one non-empty line");
  } catch (const std::runtime_error& e) {
    expectOneLine(e.what(), "a flag's error is one non-empty line");
  } catch (const std::exception& e) {
    phosphor::fuzz::fail(std::string("neither a ParseError nor a runtime_error: ") + e.what());
  }
  return 0;
}
