#pragma once
// EXR files through OpenEXR's own library. Phosphor writes and reads back
// only EXRs of its own kind (scanline or tiled, one part, float or half
// channels); going through OpenEXR rather than OpenImageIO keeps the 260
// shared libraries behind OpenImageIO out of every render's start-up
// (README, "Start-up").
//
// The header is held as Phosphor's typed metadata (image_metadata.h):
// strings, ints, floats, doubles and 4x4 matrices, which is all it writes;
// chromaticities separately. Attributes of other types are not carried
// when a tool rewrites an image (merge, relight), nor are OpenEXR's own
// (windows, channels, compression, line order), which it sets itself.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/output/image_metadata.h"
#include "core/render/pixel_window.h"

namespace phosphor {

struct ExrHeader {
  int width = 0, height = 0;  // the display window, from pixel (0, 0)
  PixelWindow data;           // the data window: the pixels the file holds
  std::vector<std::string> channels;  // in the file's order
  std::vector<bool> halfChannels;     // per channel: stored as half floats
  std::string compression = "zip";    // OpenEXR's name: zip, zips, piz, dwaa, dwab, rle, pxr24, b44, b44a, none
  ImageMetadata attributes;           // the typed attributes, in the file's order
  std::optional<std::array<float, 8>> chromaticities;  // R, G, B, white (x, y)

  // The attribute, or none (image_metadata.h).
  std::optional<MetadataValue> find(const std::string& key) const;
  // Its value as text, "" when missing.
  std::string text(const std::string& key) const;
  // Replaces the attribute, or adds it at the end.
  void set(const std::string& key, MetadataValue value);
  // The index of a channel, or -1.
  int channelIndex(const std::string& name) const;
};

struct ExrPixels {
  ExrHeader header;
  std::vector<float> pixels;  // the data window, rows from its top, channels interleaved in header order
};

// Throws std::runtime_error naming the file: not an EXR, a display window
// that does not start at (0, 0), a data window outside it, deep or
// multi-part data, or a read error.
ExrHeader readExrHeader(const std::filesystem::path& path);
ExrPixels readExr(const std::filesystem::path& path);

// Writes the data window's pixels (interleaved, header channel order) with
// the header's attributes and compression. Throws std::runtime_error naming
// the file.
void writeExrFile(const std::filesystem::path& path, const ExrHeader& header, const std::vector<float>& pixels);

}  // namespace phosphor
