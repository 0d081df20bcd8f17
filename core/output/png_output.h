#pragma once
// 8-bit PNGs written through OpenImageIO, atomically: a temporary file in
// the same folder, then a rename, so a failed write never leaves half an
// image where an earlier one was.

#include <filesystem>
#include <vector>

namespace phosphor {

// `rgb` holds width·height interleaved RGB display values in [0, 1].
void writePng8(const std::filesystem::path& path, int width, int height, const std::vector<float>& rgb);

}  // namespace phosphor
