#include "relight_command.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/output/color_preview.h"
#include "core/output/image_metadata.h"
#include "core/render/film.h"
#include "core/scene/emission_value.h"
#include "core/scene/scene_description.h"
#include "core/scene/setting_ranges.h"
#include "command_limits.h"
#include "input_image.h"
#include "output_paths.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

bool hasExtension(const std::string& path, const char* extension) {
  return lowercase(fs::path(path).extension().string()) == extension;
}

// The groups an image holds: its phosphor:lightGroups, each with layers.
std::vector<std::string> groupsOf(const ExrHeader& header, const std::string& path) {
  std::vector<std::string> groups;
  std::string list = header.text("phosphor:lightGroups");
  for (std::size_t at = 0; at < list.size();) {
    std::size_t comma = list.find(", ", at);
    groups.push_back(list.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    at = comma == std::string::npos ? list.size() : comma + 2;
  }
  auto hasLayers = [&](const std::string& g) {
    const std::string prefix = kLightGroupPrefix + g + ".";
    return std::any_of(header.channels.begin(), header.channels.end(),
                       [&](const std::string& c) { return c.rfind(prefix, 0) == 0; });
  };
  if (groups.size() < 2 || !std::all_of(groups.begin(), groups.end(), hasLayers))
    throw std::runtime_error(path + ": no light group layers (group.<name>.R, ...) to relight: render a scene "
                             "whose lights name two or more groups (\"group\" in their emission)");
  return groups;
}

// Each group's weight, in the image's group order: 1 unless given.
std::vector<double> weightsOf(const std::vector<std::string>& groups, const std::vector<GroupWeight>& given,
                              const std::string& path) {
  std::vector<double> weight(groups.size(), 1.0);
  for (const GroupWeight& w : given) {
    auto it = std::find(groups.begin(), groups.end(), w.group);
    if (it == groups.end())
      throw std::runtime_error(fmt::format("--group {}={}: {} has no light group '{}' (its groups: {})", w.group,
                                           formatNumber(w.weight), path, w.group, joinNames(groups)));
    weight[std::size_t(it - groups.begin())] = w.weight;
  }
  return weight;
}

void refuseRelit(const ExrHeader& header, const std::string& path) {
  if (!header.text(kRelightWeightsAttribute).empty())
    throw std::runtime_error(path + ": already relit (" + header.text(kRelightWeightsAttribute) +
                             "): relight the render it was made from");
}

}  // namespace

Film relitXyz(const std::string& path, const std::vector<GroupWeight>& given) {
  const ExrHeader header = readInputHeader(path);
  refuseRelit(header, path);
  const std::vector<std::string> groups = groupsOf(header, path);
  const std::vector<double> weight = weightsOf(groups, given, path);
  const std::vector<float> px = readExr(path).pixels;
  const std::size_t nc = header.channels.size();
  std::vector<std::array<int, 3>> source(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int k = 0; k < 3; ++k) {
      const std::string name = kLightGroupPrefix + groups[g] + ".XYZ." + "XYZ"[k];
      source[g][std::size_t(k)] = header.channelIndex(name);
      if (source[g][std::size_t(k)] < 0) throw std::runtime_error(path + ": no channel " + name);
    }
  const ImageWindows windows = imageWindows(header);
  const int width = windows.data.width(), height = windows.data.height();
  Film film(windows.width, windows.height, windows.data, {"X", "Y", "Z"});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float* p = &px[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * nc];
      double v[3] = {0.0, 0.0, 0.0};
      for (std::size_t g = 0; g < groups.size(); ++g)
        for (std::size_t k = 0; k < 3; ++k) v[k] += weight[g] * double(p[source[g][k]]);
      film.add(windows.data.x0 + x, windows.data.y0 + y, v);
    }
  return film;
}

std::vector<GroupWeight> parseGroupWeights(const std::vector<std::string>& values) {
  std::vector<GroupWeight> out;
  for (const std::string& v : values) {
    std::size_t eq = v.find('=');
    if (eq == std::string::npos)
      throw std::runtime_error("--group " + v + ": expected NAME=WEIGHT, for example desk=0.5");
    GroupWeight w{v.substr(0, eq), 0.0};
    const std::string number = v.substr(eq + 1);
    if (!isLightGroupName(w.group))
      throw std::runtime_error("--group " + v + ": '" + w.group +
                               "' is not a light group name (1 to 32 letters, digits, '_' or '-')");
    // Decimal, as every number on the command line (command_limits.h).
    bool decimal = isDecimalNumber(number, false);
    if (decimal) w.weight = std::strtod(number.c_str(), nullptr);
    if (!decimal || !kGroupWeightRange.contains(w.weight))
      throw std::runtime_error("--group " + v + ": the weight must be a number " + kGroupWeightRange.describe() +
                               ", found '" + number + "'");
    for (const GroupWeight& o : out)
      if (o.group == w.group) throw std::runtime_error("--group " + v + ": group '" + w.group + "' is given twice");
    out.push_back(w);
  }
  return out;
}

CLI::App* addRelightCommand(CLI::App& app, RelightOptions& o) {
  CLI::App* c = app.add_subcommand("relight", "Recombine a render's light groups with weights (switching, dimming)");
  c->add_option("image", o.image, "A render (.exr) of a scene with two or more light groups")->required();
  c->add_option("--group", o.groups, "NAME=WEIGHT, once per group to change (others weigh 1), e.g. desk=0.5");
  c->add_option("-o,--output", o.output, "The relit EXR")->required();
  c->add_option("--preview", o.preview, "Also write a display-referred PNG of it through OpenColorIO");
  c->add_option("--ocio-config", o.ocioConfig, "OpenColorIO config of the preview (default: $OCIO, else Phosphor's)");
  c->add_option("--display", o.display, "OCIO display of the preview (default: the config's default display)");
  c->add_option("--view", o.view, "OCIO view of the preview (default: the display's default view)");
  c->add_option("--exposure", o.exposure,
                "Preview exposure in stops (default: automatic, which evens out dimming: fix it to compare states)");
  c->add_flag("-q,--quiet", o.quiet, "No summary line");
  return c;
}

void checkRelightFlags(const RelightOptions& o) {
  parseGroupWeights(o.groups);
  if (!hasExtension(o.image, ".exr")) throw std::runtime_error(o.image + ": relight reads an .exr render");
  if (!hasExtension(o.output, ".exr")) throw std::runtime_error("-o " + o.output + ": name an .exr image");
  if (!o.preview.empty() && !hasExtension(o.preview, ".png"))
    throw std::runtime_error("--preview " + o.preview + ": name a .png image");
  if (o.preview.empty() && (o.ocioConfig || o.display || o.view || o.exposure))
    throw std::runtime_error("--ocio-config, --display, --view and --exposure are for the preview: give --preview too");
  if (o.exposure && !std::isfinite(*o.exposure))
    throw std::runtime_error("--exposure must be a finite number of stops");
}

namespace {

PreviewOptions previewOptionsOf(const RelightOptions& o) {
  PreviewOptions preview;
  if (o.ocioConfig) preview.config = *o.ocioConfig;
  preview.display = o.display;
  preview.view = o.view;
  preview.stops = o.exposure;
  return preview;
}

}  // namespace

int runRelight(const RelightOptions& o) {
  checkRelightFlags(o);
  const std::vector<GroupWeight> given = parseGroupWeights(o.groups);
  OutputFiles files;
  files.add("-o", o.output);
  if (!o.preview.empty()) files.add("--preview", o.preview);
  files.protect("the image to relight", o.image);
  if (o.ocioConfig) files.protect("the OCIO config", *o.ocioConfig);
  else if (const char* env = std::getenv("OCIO"); env && !o.preview.empty()) files.protect("the OCIO config ($OCIO)", env);
  if (!o.outputRoot.empty()) files.confineTo(o.outputRoot);
  files.check();
  if (!o.preview.empty()) validatePreviewOptions(previewOptionsOf(o));

  const ExrHeader header = readInputHeader(o.image);
  refuseRelit(header, o.image);
  const std::vector<std::string> groups = groupsOf(header, o.image);
  const std::vector<double> weight = weightsOf(groups, given, o.image);
  const std::vector<float> px = readExr(o.image).pixels;
  const std::size_t nc = header.channels.size(), n = header.data.pixels();

  // Each output channel: its source channels and their weights.
  struct Recipe {
    std::string name;
    std::vector<std::pair<int, double>> terms;
  };
  std::vector<Recipe> recipes;
  std::vector<std::string> dropped;
  auto indexOf = [&](const std::string& name) { return header.channelIndex(name); };
  for (const std::string& c : header.channels) {
    if (c.rfind(kLightGroupPrefix, 0) == 0) {
      std::size_t dot = c.find('.', std::string(kLightGroupPrefix).size());
      std::string g = c.substr(std::string(kLightGroupPrefix).size(), dot - std::string(kLightGroupPrefix).size());
      auto it = std::find(groups.begin(), groups.end(), g);
      if (it == groups.end()) throw std::runtime_error(o.image + ": channel " + c + " of no group in phosphor:lightGroups");
      recipes.push_back({c, {{indexOf(c), weight[std::size_t(it - groups.begin())]}}});
      continue;
    }
    Recipe r{c, {}};
    for (std::size_t g = 0; g < groups.size(); ++g) {
      int source = indexOf(kLightGroupPrefix + groups[g] + "." + c);
      if (source < 0) break;
      r.terms.push_back({source, weight[g]});
    }
    if (r.terms.size() == groups.size()) recipes.push_back(r);
    else dropped.push_back(c);
  }

  std::vector<float> out(n * recipes.size());
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t k = 0; k < recipes.size(); ++k) {
      double sum = 0.0;
      for (const auto& [source, w] : recipes[k].terms) sum += w * double(px[p * nc + std::size_t(source)]);
      out[p * recipes.size() + k] = float(sum);
      // An input written by another tool can hold values the weights push past a float.
      if (!std::isfinite(out[p * recipes.size() + k]))
        throw std::runtime_error(o.image + ": channel " + recipes[k].name + " at pixel " + std::to_string(p) +
                                 " relights to " + formatNumber(sum) + ", beyond a float: lower the weights");
    }

  ExrHeader relit = header;
  relit.channels.clear();
  relit.halfChannels.clear();
  for (const Recipe& r : recipes) {
    relit.channels.push_back(r.name);
    relit.halfChannels.push_back(header.halfChannels[std::size_t(indexOf(r.name))]);
  }
  std::vector<std::string> shown;
  for (std::size_t g = 0; g < groups.size(); ++g) shown.push_back(groups[g] + "=" + formatNumber(weight[g]));
  relit.set(kRelightWeightsAttribute, joinNames(shown));
  relit.set("phosphor:relitFrom", fs::path(o.image).filename().string());
  writeExrFile(files.stagingPath(o.output), relit, out);

  // The preview from the same weights (relitXyz), through the render's own preview code.
  if (!o.preview.empty()) writePreviewPng(files.stagingPath(o.preview), relitXyz(o.image, given), previewOptionsOf(o));
  files.commit();
  if (!o.quiet)
    fmt::print(stderr, "phosphor: relit {} with {}{} -> {}\n", o.image, joinNames(shown),
               dropped.empty() ? "" : fmt::format(" (left out {} channels no group splits)", dropped.size()),
               o.preview.empty() ? o.output : o.output + " and " + o.preview);
  return 0;
}

}  // namespace phosphor
