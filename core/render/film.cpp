#include "film.h"

#include <algorithm>
#include <stdexcept>

namespace phosphor {
namespace {

// Checked before anything is allocated (the scene parser has refused such crops already).
PixelWindow insideTheImage(int width, int height, PixelWindow w) {
  if (w.x0 < 0 || w.y0 < 0 || w.x1 > width || w.y1 > height || w.x1 <= w.x0 || w.y1 <= w.y0)
    throw std::logic_error("the film's window lies outside its image or is empty");
  return w;
}

}  // namespace

Film::Film(int width, int height, PixelWindow window, std::vector<std::string> channels)
    : width_(width), height_(height), window_(insideTheImage(width, height, window)),
      channels_(std::move(channels)), sums_(window_.pixels() * channels_.size(), 0.0), counts_(window_.pixels(), 0u) {}

double Film::mean(int x, int y, std::size_t c) const {
  std::uint32_t n = count(x, y);
  return n ? sums_[index(x, y) * channels_.size() + c] / n : 0.0;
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
