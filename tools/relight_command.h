#pragma once
// `phosphor relight IMAGE.exr --group desk=0.5 --group window=0 -o OUT.exr
// [--preview OUT.png [--exposure STOPS --display D --view V]]`: a render's light groups (README "Light groups")
// recombined with weights, so that switching and dimming need no new
// render. Each beauty channel that every group has (R, G, B, XYZ.X/Y/Z,
// the extra sensor channels) becomes Σ_g w_g · group.<g>.<channel>, each
// group layer is kept scaled by its weight, and unlisted groups weigh 1.
// Channels no group splits (spectral bins, the sample count) are left out,
// since the weights cannot be applied to them. The header is kept, with
// the weights in phosphor:relightWeights; resume and merge refuse a relit
// image.

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace phosphor {

class Film;

inline constexpr const char* kRelightWeightsAttribute = "phosphor:relightWeights";

struct RelightOptions {
  std::string image, output, preview;
  std::vector<std::string> groups;  // NAME=WEIGHT
  // The preview's colour, as render's: give --exposure to compare relit
  // previews, since the automatic one brings every state to one brightness.
  std::optional<std::string> ocioConfig, display, view;
  std::optional<double> exposure;
  bool quiet = false;
  std::string outputRoot;  // batch: every output must lie under it
};

struct GroupWeight {
  std::string group;
  double weight = 1.0;
};

// `--group` values as group names and weights: throws std::runtime_error
// for a malformed value (no '=', a name that is no light group name, a
// weight that is not a finite number ≥ 0) or a group given twice.
std::vector<GroupWeight> parseGroupWeights(const std::vector<std::string>& values);

// The XYZ of a render with its light groups weighed: Σ_g w_g ·
// group.<g>.XYZ.X/Y/Z over the image's groups, those not in `weights` at
// 1; a film of the image's window, channels X, Y, Z. Throws for an image
// without group layers, an unknown group or a relit image.
Film relitXyz(const std::string& path, const std::vector<GroupWeight>& weights);

CLI::App* addRelightCommand(CLI::App& app, RelightOptions& options);
// What needs no file: the --group values and the outputs' extensions.
void checkRelightFlags(const RelightOptions& options);
int runRelight(const RelightOptions& options);

}  // namespace phosphor
