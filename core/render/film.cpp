#include "film.h"

#include <algorithm>

namespace phosphor {

Film::Film(int width, int height, std::vector<std::string> channels)
    : width_(width), height_(height), channels_(std::move(channels)),
      sums_(std::size_t(width) * height * channels_.size(), 0.0),
      counts_(std::size_t(width) * height, 0u) {}

double Film::mean(int x, int y, std::size_t c) const {
  std::uint32_t n = count(x, y);
  return n ? sums_[(std::size_t(y) * width_ + x) * channels_.size() + c] / n : 0.0;
}

std::vector<float> Film::meanImage() const {
  std::vector<float> out(sums_.size());
  std::size_t nc = channels_.size();
  for (std::size_t p = 0; p < counts_.size(); ++p)
    for (std::size_t c = 0; c < nc; ++c)
      out[p * nc + c] = counts_[p] ? static_cast<float>(sums_[p * nc + c] / counts_[p]) : 0.0f;
  return out;
}

std::uint32_t Film::minCount() const { return *std::min_element(counts_.begin(), counts_.end()); }
std::uint32_t Film::maxCount() const { return *std::max_element(counts_.begin(), counts_.end()); }

}  // namespace phosphor
