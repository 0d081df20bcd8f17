#pragma once
// `phosphor compare IMAGE.exr REFERENCE.exr [--channel C] [--white Y_w] [--json]`:
// the error metrics of tools/image_metrics.h on luminance (XYZ.Y, else a
// lone Y, or the channel named by --channel) and on every channel, the mean CIEDE2000 of
// the colour when both have XYZ, and the count of non-finite pixels.
// Images of different size or different channels are an error naming both
// files and what differs.


#include <optional>
#include <string>

// CLI11 is header-only and costs seconds per file: only the .cpp files that
// declare options include it.
namespace CLI {
class App;
}  // namespace CLI

namespace phosphor {

struct CompareOptions {
  std::string image, reference;
  std::optional<std::string> channel;  // none: XYZ.Y when the image has it, else Y
  std::optional<double> whiteLuminance;
  bool json = false;
};

// `phosphor compare` and its options, added to `app`.
CLI::App* addCompareCommand(CLI::App& app, CompareOptions& options);
int runCompare(const CompareOptions& options);

}  // namespace phosphor
