#include "resume_render.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/output/exr_layers.h"
#include "core/render/sample_range.h"
#include "core/scene/scene_inputs.h"
#include "input_image.h"
#include "relight_command.h"
#include "integrators/render_passes.h"

namespace phosphor {

ResumedRender readRenderToResume(const std::filesystem::path& exr, const Scene& scene,
                                 const std::map<std::string, MetadataValue>& settings) {
  const std::string name = exr.string();
  if (!std::filesystem::exists(exr)) throw std::runtime_error(name + ": no such image to resume");
  const ExrHeader header = readInputHeader(exr);
  if (!header.text(kRelightWeightsAttribute).empty())
    throw std::runtime_error(name + ": cannot resume a relit image (phosphor relight changed its pixels): resume "
                             "the render it was made from, then relight again");
  // The pixels first: a crop is the file's data window, and a resume
  // continues those pixels only (before the settings, since an edited crop
  // changes the scene's hash too, and this says what changed).
  const CameraDesc& cam = scene.cameraDesc();
  const ImageWindows held = imageWindows(header), wanted{cam.width, cam.height, pixelWindow(cam)};
  if (held != wanted)
    throw std::runtime_error(fmt::format("{}: cannot resume: it holds {} and this render {}; resume with the "
                                         "crop and resolution it was rendered with",
                                         name, describeWindows(held), describeWindows(wanted)));
  for (const auto& [key, value] : settings) {
    if (key == kInputsAttribute) {
      std::string change = describeInputChange(header.text(key), metadataText(value));
      if (!change.empty()) throw std::runtime_error(name + ": cannot resume: " + change);
      continue;
    }
    if (header.text(key) != metadataText(value))
      throw std::runtime_error(fmt::format("{}: cannot resume: {} is '{}' there and '{}' here", name, key,
                                           header.text(key), metadataText(value)));
  }
  if (header.text("acesImageContainerFlag") == "1")
    throw std::runtime_error(name + ": cannot resume an ACES container (it holds R, G, B only: render to ACEScg to resume)");
  for (bool half : header.halfChannels)
    if (half) throw std::runtime_error(name + ": cannot resume a half-float image (render without --half)");
  const std::vector<float> px = readExr(exr).pixels;
  const std::size_t nc = header.channels.size();

  ResumedRender out{emptyOutcome(scene).film};
  std::vector<int> source;
  for (const std::string& c : out.film.channels()) {
    std::string want = exrChannelOf(out.film, c);
    int index = header.channelIndex(want);
    if (index < 0) throw std::runtime_error(name + ": cannot resume: no channel " + want);
    source.push_back(index);
  }
  int countChannel = header.channelIndex(kSampleCountChannel);
  // Without a count channel every pixel has sppMin samples (an interrupt
  // that came after the last tile of a pass leaves spp one short of it).
  std::uint64_t spp = headerCount(header, exr, header.text("phosphor:sppMin").empty() ? "phosphor:spp" : "phosphor:sppMin", "0");
  requireSampleRange(0, spp, name);
  if (countChannel < 0 && header.text("phosphor:sppMin") != header.text("phosphor:sppMax") &&
      header.text("phosphor:sppMin") != "0")
    throw std::runtime_error(name + ": cannot resume: pixels have different sample counts and the image does not say which");
  std::uint64_t first = headerCount(header, exr, "phosphor:firstSample", "0");
  requireSampleRange(first, spp, name);
  out.firstSample = std::uint32_t(first);
  out.seconds = headerNumber(header, exr, "phosphor:seconds", "0");

  const PixelWindow w = held.data;  // the file's pixels, rows from the window's top
  std::uint32_t fewest = ~0u;
  std::vector<double> means(source.size());
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x) {
      const float* p = &px[(std::size_t(y - w.y0) * std::size_t(w.width()) + std::size_t(x - w.x0)) * nc];
      for (std::size_t c = 0; c < source.size(); ++c) means[c] = p[source[c]];
      std::uint32_t count = std::uint32_t(spp);
      if (countChannel >= 0) {
        float c = p[countChannel];  // a float to integer conversion out of range is undefined
        if (!(c >= 0.0f && c <= 4294967295.0f) || c != std::floor(c))
          throw std::runtime_error(fmt::format("{}: cannot resume: pixel ({}, {}) has a sample count of {}", name, x, y, c));
        count = std::uint32_t(c);
      }
      out.film.restore(x, y, means.data(), count);
      fewest = std::min(fewest, count);
    }
  out.samples = fewest == ~0u ? 0 : fewest;
  return out;
}

}  // namespace phosphor
