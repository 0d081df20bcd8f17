#pragma once
// Display-referred previews through OpenColorIO: the film's CIE XYZ (D65)
// goes through an OCIO display/view transform to an 8-bit PNG written by
// OpenImageIO. All colour conversions are OCIO's; nothing is hand-written.
//
// The config is ocioConfigPath (spectral/data_directory.h): --ocio-config,
// $OCIO, or data/ocio/config.ocio.
// Exposure: `stops` scales the film by 2^stops before the view; without it
// the image is scaled so that its log-average luminance maps to 0.18
// (Reinhard et al. 2002's key value), which is what a preview of absolute
// cd/m² needs.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/render/film.h"

namespace phosphor {

struct PreviewOptions {
  std::optional<std::filesystem::path> config;  // else $OCIO, else data/ocio/config.ocio
  std::string display = "sRGB";
  std::string view = "ACES 1.0 - SDR Video";
  std::optional<double> stops;  // none: automatic exposure
};

// Checks the config, display and view now, so that a bad name fails before
// a long render (std::runtime_error listing the valid names).
void validatePreviewOptions(const PreviewOptions& options);

// The film's display-referred values in [0, 1], interleaved RGB, for the
// pixels of its window (a crop's, else the whole image). The film must have
// channels X, Y, Z.
std::vector<float> previewPixels(const Film& film, const PreviewOptions& options);

// Writes the preview PNG atomically (temporary file, then rename).
void writePreviewPng(const std::filesystem::path& path, const Film& film, const PreviewOptions& options);

}  // namespace phosphor
