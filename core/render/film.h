#pragma once
// The film: per pixel, the running sum of every sensor channel (double) and
// the number of samples taken. Integrators hand it finished estimates
// (integrators/spectral_estimate.h divides by the wavelength pdf); the film
// only accumulates. A pixel belongs to one tile, and a tile is rendered by
// one thread at a time, so adds need no atomics and their order per pixel is
// fixed: the image is bit-identical for any thread count.

#include <cstdint>
#include <string>
#include <vector>

namespace phosphor {

class Film {
 public:
  Film(int width, int height, std::vector<std::string> channels);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::string>& channels() const { return channels_; }
  std::size_t channelCount() const { return channels_.size(); }

  // One sample's channel values (channelCount() of them).
  void add(int x, int y, const double* values) {
    double* sum = &sums_[(std::size_t(y) * width_ + x) * channels_.size()];
    for (std::size_t c = 0; c < channels_.size(); ++c) sum[c] += values[c];
    ++counts_[std::size_t(y) * width_ + x];
  }

  std::uint32_t count(int x, int y) const { return counts_[std::size_t(y) * width_ + x]; }

  // Sets a pixel back to `count` samples whose means are `means` (resuming
  // a render from its EXR: the sums are means × count, to float rounding).
  void restore(int x, int y, const double* means, std::uint32_t count) {
    double* sum = &sums_[(std::size_t(y) * width_ + x) * channels_.size()];
    for (std::size_t c = 0; c < channels_.size(); ++c) sum[c] = means[c] * count;
    counts_[std::size_t(y) * width_ + x] = count;
  }
  // Mean of channel c at a pixel; 0 for a pixel with no samples.
  double mean(int x, int y, std::size_t c) const;
  // The whole image, interleaved channels, as float (what the EXR holds).
  std::vector<float> meanImage() const;
  std::uint32_t minCount() const;
  std::uint32_t maxCount() const;
  const std::vector<double>& sums() const { return sums_; }

 private:
  int width_, height_;
  std::vector<std::string> channels_;
  std::vector<double> sums_;
  std::vector<std::uint32_t> counts_;
};

}  // namespace phosphor
