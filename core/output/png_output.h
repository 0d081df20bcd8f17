#pragma once
// 8-bit PNGs written through libpng, atomically: a temporary file in
// the same folder, then a rename, so a failed write never leaves half an
// image where an earlier one was.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace phosphor {

// What a PNG says about itself: `srgb` writes the sRGB chunk (with its gAMA
// and cHRM), so viewers and browsers show the values as sRGB; `text`
// becomes tEXt chunks, after "Software" = "Phosphor".
struct PngTags {
  bool srgb = true;
  std::vector<std::pair<std::string, std::string>> text;
};

// `rgb` holds width·height interleaved RGB display values in [0, 1].
void writePng8(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgb,
               const PngTags& tags = {});

}  // namespace phosphor
