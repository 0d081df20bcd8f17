#pragma once
// The film: per pixel of the render's window (the crop, else the whole
// image), the running sum of every sensor channel (double) and the number
// of samples taken. Pixels are named by their image coordinates; only the
// window's are stored. Integrators hand it finished estimates
// (integrators/spectral_estimate.h divides by the wavelength pdf); the film
// only accumulates. A pixel belongs to one tile, and a tile is rendered by
// one thread at a time, so adds need no atomics and their order per pixel is
// fixed: the image is bit-identical for any thread count.

#include <cstdint>
#include <string>
#include <vector>

#include "core/render/pixel_window.h"

namespace phosphor {

class Film {
 public:
  // The window's pixels of a width × height image.
  Film(int width, int height, PixelWindow window, std::vector<std::string> channels);
  // The whole image.
  Film(int width, int height, std::vector<std::string> channels)
      : Film(width, height, PixelWindow{0, 0, width, height}, std::move(channels)) {}

  // The image's size (the EXR's display window), and the pixels held (its
  // data window): add, count, restore and mean take pixels of the window.
  int width() const { return width_; }
  int height() const { return height_; }
  const PixelWindow& window() const { return window_; }
  bool holdsWholeImage() const { return window_ == PixelWindow{0, 0, width_, height_}; }
  const std::vector<std::string>& channels() const { return channels_; }
  std::size_t channelCount() const { return channels_.size(); }

  // One sample's channel values (channelCount() of them) at a pixel of the window.
  void add(int x, int y, const double* values) {
    double* sum = &sums_[index(x, y) * channels_.size()];
    for (std::size_t c = 0; c < channels_.size(); ++c) sum[c] += values[c];
    ++counts_[index(x, y)];
  }

  std::uint32_t count(int x, int y) const { return counts_[index(x, y)]; }

  // Sets a pixel back to `count` samples whose means are `means` (resuming
  // a render from its EXR: the sums are means × count, to float rounding).
  void restore(int x, int y, const double* means, std::uint32_t count) {
    double* sum = &sums_[index(x, y) * channels_.size()];
    for (std::size_t c = 0; c < channels_.size(); ++c) sum[c] = means[c] * count;
    counts_[index(x, y)] = count;
  }
  // Mean of channel c at a pixel; 0 for a pixel with no samples.
  double mean(int x, int y, std::size_t c) const;
  // The window's pixels, rows from its top, interleaved channels, as float
  // (what the EXR's data window holds).
  std::vector<float> meanImage() const;
  // The fewest and most samples of a pixel of the window.
  std::uint32_t minCount() const;
  std::uint32_t maxCount() const;
  const std::vector<double>& sums() const { return sums_; }

 private:
  std::size_t index(int x, int y) const {
    return std::size_t(y - window_.y0) * std::size_t(window_.width()) + std::size_t(x - window_.x0);
  }

  int width_, height_;
  PixelWindow window_;
  std::vector<std::string> channels_;
  std::vector<double> sums_;
  std::vector<std::uint32_t> counts_;
};

}  // namespace phosphor
