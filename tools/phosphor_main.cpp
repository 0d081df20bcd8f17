// phosphor: the command-line program (the options are command_line.h's).
// Every error, a bad command line too, is one line on stderr,
// "phosphor: error: ...", and exit code 1.

#include <fmt/core.h>

#include <exception>
#include <new>

#include "command_line.h"
#include "spectral/input_error.h"

int main(int argc, char** argv) {
  phosphor::CommandLine cli;
  try {
    cli.parse(argc, argv);
    return cli.run();
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that exit 0.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return cli.exitFor(e);
    fmt::print(stderr, "phosphor: error: {}\n", phosphor::InputError::oneLine(cli.message(e)));
    return 1;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "phosphor: error: out of memory (a smaller --resolution or fewer spectral bins needs less)\n");
    return 1;
  } catch (const std::exception& e) {
    // Every message stays one line: a path may hold a newline.
    fmt::print(stderr, "phosphor: error: {}\n", phosphor::InputError::oneLine(e.what()));
    return 1;
  }
}
