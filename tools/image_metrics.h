#pragma once
// Error metrics of a rendered image against a reference, the ones the CMIS
// paper (West et al. 2020) and the denoising literature report, per channel:
//
//   relMSE = mean((I − R)² / (R² + 0.01))        relative MSE
//   MSE    = mean((I − R)²)
//   SMAPE  = mean(|I − R| / (|I| + |R| + 0.01))   in [0, 1]
//   MAPE   = mean(|I − R| / (|R| + 0.01))
//
// and the mean CIEDE2000 of the colour, from the XYZ layers, in CIELAB
// against a D65 white of luminance Y_w (by default the reference's 99th
// percentile luminance, so that a lamp seen directly does not set white).
// Pixels where either image is not finite are counted and left out.

#include <optional>
#include <string>
#include <vector>

namespace phosphor {

struct FloatImage {
  int width = 0, height = 0;
  std::vector<std::string> channels;
  std::vector<float> pixels;  // interleaved

  int channel(const std::string& name) const;  // -1 when absent
  std::size_t pixelCount() const { return std::size_t(width) * height; }
};

struct ChannelErrors {
  double relMse = 0, mse = 0, smape = 0, mape = 0;
  long nonFinite = 0;
};

ChannelErrors channelErrors(const FloatImage& image, int imageChannel, const FloatImage& reference,
                            int referenceChannel);

struct ColourErrors {
  double meanDeltaE2000 = 0;
  double whiteLuminance = 0;  // Y_w, on the images' scale
  long nonFinite = 0;
};

// Needs XYZ.X, XYZ.Y, XYZ.Z (or X, Y, Z) in both images; none otherwise.
std::optional<ColourErrors> colourErrors(const FloatImage& image, const FloatImage& reference,
                                         std::optional<double> whiteLuminance = std::nullopt);

}  // namespace phosphor
