#include "command_line.h"

#include <fmt/core.h>

#include <cctype>

#include "command_limits.h"
#include "core/output/version.h"
#include "spectral/input_error.h"
#include "spectrum_commands.h"
#include "merge_command.h"
#include "photometry_info.h"
#include "spectral/photometry/photometric_file.h"

namespace phosphor {

CommandLine::CommandLine() {
  app_.set_version_flag("--version", [] {
    return std::string("phosphor ") + version() + "\n" + dependencyVersions();
  });
  app_.require_subcommand(0, 1);

  // Each command declares its own options (the *_command.h files).
  spectraCmd_ = addSpectraCommand(app_, spectrumOptions_);
  infoCmd_ = addInfoCommand(app_, spectrumOptions_);
  renderCmd_ = addRenderCommand(app_, renderOptions_);
  measureCmd_ = addMeasureCommand(app_, measureOptions_);
  batchCmd_ = addBatchCommand(app_, batchOptions_);
  mergeCmd_ = addMergeCommand(app_, mergeOptions_);
  compareCmd_ = addCompareCommand(app_, compareOptions_);
  relightCmd_ = addRelightCommand(app_, relightOptions_);

  // CLI11 reads "010" as octal 8, "0x10" as 16 and "0x1p2" as 4: numbers
  // on the command line are decimal, as in the scene file.
  for (CLI::App* sub : app_.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* opt : sub->get_options([](CLI::Option*) { return true; })) {
      std::string type = opt->get_type_name();
      bool whole = type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
      if (!whole && type.rfind("FLOAT", 0) != 0) continue;
      opt->transform(CLI::Validator(
          [whole](std::string& value) -> std::string {
            if (!isDecimalNumber(value, whole))
              return value + ": expected a " + (whole ? "whole number" : "number") + ", in decimal";
            std::size_t digits = value[0] == '+' || value[0] == '-' ? 1 : 0, end = digits;
            while (end + 1 < value.size() && value[end] == '0' && std::isdigit(static_cast<unsigned char>(value[end + 1])))
              ++end;
            value.erase(digits, end - digits);  // "010" is ten
            return "";
          },
          "", "decimal"));
    }
}

void CommandLine::parse(int argc, const char* const* argv) { app_.parse(argc, argv); }

void CommandLine::checkFlags() const {
  // The messages quote what was typed, and a path may hold a newline (found
  // by the command-line fuzzer): escaped here, once, for every check.
  try {
    checkGivenFlags();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(InputError::oneLine(e.what()));
  }
}

void CommandLine::checkGivenFlags() const {
  if (*renderCmd_) {
    // What only the command line knows: which flags were given at all. A
    // flag that would be ignored is an error, not silence.
    auto given = [&](const char* flag) { return renderCmd_->count(flag) > 0; };
    for (const auto& [flag, value] : {std::pair{"--preview", &renderOptions_.preview},
                                      std::pair{"--falsecolor", &renderOptions_.falsecolor}})
      if (given(flag) && value->empty()) throw std::runtime_error(std::string(flag) + ": no file named");
    const std::string& out = renderOptions_.output;
    bool preview = given("--preview") || (out.size() > 4 && out.compare(out.size() - 4, 4, ".png") == 0);
    for (const char* flag : {"--exposure", "--display", "--view"})
      if (given(flag) && !preview)
        throw std::runtime_error(std::string(flag) + " is for the preview: give --preview too (or -o a .png)");
    for (const char* flag : {"--falsecolor-range", "--falsecolor-map"})
      if (given(flag) && !given("--falsecolor"))
        throw std::runtime_error(std::string(flag) + " is for the false colour image: give --falsecolor too");
    if (given("--spectral-range") && !given("--spectral-bins"))
      throw std::runtime_error("--spectral-range is the range of the spectral bins: give --spectral-bins too");
    checkRenderFlags(renderOptions_);
  }
  if (*measureCmd_) checkMeasureFlags(measureOptions_);
  if (*relightCmd_) checkRelightFlags(relightOptions_);
  if (*infoCmd_ && infoCmd_->count("--observer") > 0 && isPhotometricFileName(spectrumOptions_.spectrum))
    throw std::runtime_error("--observer is for spectra: a photometric file (.ies, .ldt) has no spectrum");
  if (*infoCmd_ && (infoCmd_->count("--role") > 0 || infoCmd_->count("--write-csv") > 0) &&
      isPhotometricFileName(spectrumOptions_.spectrum))
    throw std::runtime_error("--role and --write-csv are for spectra: a photometric file (.ies, .ldt) has none");
  if (*infoCmd_ && infoCmd_->count("--role") > 0 &&
      !(spectrumOptions_.spectrum.starts_with("{") || spectrumOptions_.spectrum.starts_with("[")))
    throw std::runtime_error("--role is for a spectrum form given as JSON, such as '{\"rgb\": [0.8, 0.1, 0.1]}'");
}

int CommandLine::run() const {
  checkFlags();
  if (*renderCmd_) return runRender(renderOptions_);
  if (*compareCmd_) return runCompare(compareOptions_);
  if (*relightCmd_) return runRelight(relightOptions_);
  if (*measureCmd_) return runMeasure(measureOptions_);
  if (*batchCmd_) return runBatch(batchOptions_);
  if (*mergeCmd_) return runMerge(mergeOptions_.parts, mergeOptions_.output, mergeOptions_.quiet);
  if (*spectraCmd_) return listSpectra(spectrumOptions_.kind);
  if (*infoCmd_) {
    // A luminaire's photometric file by its extension, else a spectrum.
    if (isPhotometricFileName(spectrumOptions_.spectrum)) return describePhotometry(spectrumOptions_.spectrum);
    return describeSpectrum(spectrumOptions_);
  }
  fmt::print("{}", app_.help());
  return 0;
}

namespace {

// CLI11's type names as words.
std::string expected(const std::string& type) {
  std::string base = type.substr(0, type.find(' '));  // "INT x 2" -> "INT"
  if (base == "INT") return "a whole number";
  if (base == "UINT") return "a whole number in [0, 4294967295]";
  if (base == "FLOAT") return "a number";
  return "a " + type;
}

}  // namespace

std::string CommandLine::message(const CLI::ParseError& e) const {
  std::string text = e.what();
  for (char& c : text)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.empty()) text = e.get_name();
  std::vector<CLI::App*> chosen = app_.get_subcommands();
  const CLI::App* sub = chosen.empty() ? &app_ : chosen.front();
  // "Could not convert: --spp = 1.5" -> "--spp 1.5 is not a whole number".
  const std::string conversion = "Could not convert: ";
  if (text.rfind(conversion, 0) == 0) {
    std::string rest = text.substr(conversion.size());
    std::size_t eq = rest.find(" = ");
    if (eq != std::string::npos) {
      std::string name = rest.substr(0, eq), value = rest.substr(eq + 3);
      if (const CLI::Option* opt = sub->get_option_no_throw(name)) {
        if (opt->get_items_expected_max() > 1)
          for (char& c : value)
            if (c == ',') c = ' ';
        text = name + " " + value + ": expected " + expected(opt->get_type_name());
      }
    }
  }
  // A validator's "--spp: 1.5: expected ..." -> "--spp 1.5: expected ...".
  std::size_t colon = text.find(": ");
  if (text.rfind("-", 0) == 0 && colon != std::string::npos && text.find(": expected ", colon + 2) != std::string::npos &&
      sub->get_option_no_throw(text.substr(0, colon)))
    text.erase(colon, 1);
  std::string command = sub == &app_ ? "" : sub->get_name() + " ";
  return command.empty() ? text + " (see phosphor --help)"
                         : sub->get_name() + ": " + text + " (see phosphor " + command + "--help)";
}

}  // namespace phosphor
