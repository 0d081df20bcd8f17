#pragma once
// The phosphor command line: every subcommand and option (CLI11), parsed
// into the commands' option structs, and what a bad command line says.
// phosphor_main.cpp parses and runs; tests/fuzz/command_line_fuzzer.cpp
// parses and checks without running anything.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "batch_command.h"
#include "compare_command.h"
#include "measure_command.h"
#include "merge_command.h"
#include "relight_command.h"
#include "render_command.h"
#include "spectrum_commands.h"

namespace phosphor {

class CommandLine {
 public:
  CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  // Throws CLI::ParseError (see commandLineMessage) for a bad command line.
  void parse(int argc, const char* const* argv);
  // The checks of the parsed values that touch no file (ranges, extensions):
  // throws std::runtime_error with a one-line message. run() does them too.
  void checkFlags() const;
  // Runs the chosen subcommand; returns the exit code.
  int run() const;

  // The help of the chosen subcommand, or the program's.
  std::string help() const { return app_.help(); }
  // --help and --version (exit code 0), through CLI11's own printing.
  int exitFor(const CLI::ParseError& e) const { return app_.exit(e); }
  // A bad command line as the one line after "phosphor: error: ", naming
  // the subcommand and the option ("render: --spp: '1.5' is not an
  // integer"); never empty, never more than one line.
  std::string message(const CLI::ParseError& e) const;

 private:
  void checkGivenFlags() const;  // checkFlags before the messages are escaped

  CLI::App app_{"Phosphor: a spectral renderer for peaky light", "phosphor"};
  CLI::App *spectraCmd_, *infoCmd_, *renderCmd_, *measureCmd_, *batchCmd_, *mergeCmd_, *compareCmd_, *relightCmd_;
  SpectrumCommandOptions spectrumOptions_;
  RenderCommandOptions renderOptions_;
  MeasureCommandOptions measureOptions_;
  BatchCommandOptions batchOptions_;
  MergeCommandOptions mergeOptions_;
  CompareOptions compareOptions_;
  RelightOptions relightOptions_;
};

}  // namespace phosphor
