#include "preview_from_exr.h"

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
  const ExrPixels image = readInputImage(exr);
  int c[3];
  for (int k = 0; k < 3; ++k) {
    std::string name = std::string("XYZ.") + "XYZ"[k];
    c[k] = image.header.channelIndex(name);
    if (c[k] < 0) throw std::runtime_error(exr.string() + ": no " + name + " layer to preview");
  }
  // A crop's data window is the film's window: the previews show its pixels.
  const ImageWindows windows = imageWindows(image.header);
  const int width = windows.data.width(), height = windows.data.height();
  const std::size_t nc = image.header.channels.size();
  Film film(windows.width, windows.height, windows.data, {"X", "Y", "Z"});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float* p = &image.pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * nc];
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
