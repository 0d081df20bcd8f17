#include "preview_from_exr.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "core/output/color_preview.h"
#include "input_image.h"
#include "core/output/falsecolor_preview.h"

namespace phosphor {

void writePreviewsFromExr(const std::filesystem::path& exr, const std::filesystem::path& preview,
                          const std::filesystem::path& falsecolor, double exposure) {
  auto in = openInputImage(exr);
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> px(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()))
    throw std::runtime_error(exr.string() + ": cannot read: " + in->geterror());
  int c[3];
  for (int k = 0; k < 3; ++k) {
    std::string name = std::string("XYZ.") + "XYZ"[k];
    auto it = std::find(spec.channelnames.begin(), spec.channelnames.end(), name);
    if (it == spec.channelnames.end()) throw std::runtime_error(exr.string() + ": no " + name + " layer to preview");
    c[k] = int(it - spec.channelnames.begin());
  }
  // A crop's data window is the film's window: the previews show its pixels.
  const ImageWindows windows = imageWindows(spec, exr);
  Film film(windows.width, windows.height, windows.data, {"X", "Y", "Z"});
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      const float* p = &px[(std::size_t(y) * spec.width + x) * spec.nchannels];
      double v[3] = {p[c[0]], p[c[1]], p[c[2]]};
      film.add(windows.data.x0 + x, windows.data.y0 + y, v);
    }
  writePreviewPng(preview, film, PreviewOptions{});
  FalseColorOptions f;
  f.luminanceScale = 1.0 / exposure;
  std::string warning = writeFalseColorPng(falsecolor, film, f);
  if (!warning.empty()) fmt::print(stderr, "phosphor: warning: {}: {}\n", falsecolor.string(), warning);
}

}  // namespace phosphor
