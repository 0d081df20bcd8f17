#pragma once
// Display-referred previews through OpenColorIO: the film's CIE XYZ (D65)
// goes through an OCIO display/view transform to an 8-bit PNG written by
// OpenImageIO. All colour conversions are OCIO's; nothing is hand-written.
//
// The config is ocioConfigPath (spectral/data_directory.h): --ocio-config,
// $OCIO, or data/ocio/config.ocio; the film's XYZ is the config's
// cie_xyz_d65_interchange role (ocio_roles.h).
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
  std::optional<std::string> display;  // else the config's default display
  std::optional<std::string> view;     // else the display's default view
  std::optional<double> stops;  // none: automatic exposure
};

// Checks the config, display and view now, so that a bad name fails before
// a long render (std::runtime_error listing the valid names).
void validatePreviewOptions(const PreviewOptions& options);

// The display and view a preview goes through: the chosen ones, else the
// config's defaults. Throws as validatePreviewOptions.
struct PreviewTransform {
  std::string display, view;
};
PreviewTransform previewTransform(const PreviewOptions& options);

// A preview and how it was made: the display and view, the exposure in
// stops (chosen, or automatic), and whether the display is sRGB (its
// conversion from XYZ is OCIO's built-in sRGB one), so the PNG can say so.
struct PreviewImage {
  std::vector<float> rgb;  // display values in [0, 1], interleaved, for the film's window
  PreviewTransform transform;
  double stops = 0.0;
  bool automatic = true;
  bool srgb = false;
};
PreviewImage renderPreview(const Film& film, const PreviewOptions& options);

// The film's display-referred values in [0, 1], interleaved RGB, for the
// pixels of its window (a crop's, else the whole image). The film must have
// channels X, Y, Z.
std::vector<float> previewPixels(const Film& film, const PreviewOptions& options);

// Writes the preview PNG atomically (temporary file, then rename), tagged
// sRGB (the sRGB chunk) when the display is, and with the display, view and
// exposure as text chunks (phosphor_display, phosphor_view,
// phosphor_exposure_stops, phosphor_exposure).
void writePreviewPng(const std::filesystem::path& path, const Film& film, const PreviewOptions& options);
void writePreviewPng(const std::filesystem::path& path, const PreviewImage& preview, int width, int height);

}  // namespace phosphor
