#include "roulette_boost.h"

#include <algorithm>
#include <cmath>

namespace phosphor {

RouletteBoost::RouletteBoost(const PixelWindow& window, int imageWidth, int imageHeight) : window_(window) {
  const int blocksX = (imageWidth + kPilotBlock - 1) / kPilotBlock, blocksY = (imageHeight + kPilotBlock - 1) / kPilotBlock;
  blocks_ = {std::max(window.x0 / kPilotBlock - 1, 0), std::max(window.y0 / kPilotBlock - 1, 0),
             std::min((window.x1 + kPilotBlock - 1) / kPilotBlock + 1, blocksX),
             std::min((window.y1 + kPilotBlock - 1) / kPilotBlock + 1, blocksY)};
  pilot_.assign(blocks_.pixels(), 0.0);
  darkness_.assign(window.pixels(), 1.0);
  // Block centres of a kRouletteGridSide² grid over the whole image (fewer
  // where the image has fewer blocks), the same for every crop.
  const int nx = std::min(kRouletteGridSide, blocksX), ny = std::min(kRouletteGridSide, blocksY);
  grid_.reserve(std::size_t(std::max(nx, 0)) * std::size_t(std::max(ny, 0)));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      grid_.push_back({int((std::int64_t(2 * i + 1) * blocksX) / (2 * nx)), int((std::int64_t(2 * j + 1) * blocksY) / (2 * ny))});
  gridValue_.assign(grid_.size(), 0.0);
}

void RouletteBoost::finish() {
  // The median of the positive grid values, which neither a visible lamp
  // nor a black background moves far, times kTypicalOverMedian.
  std::vector<double> positive;
  positive.reserve(gridValue_.size());
  for (double v : gridValue_)
    if (v > 0.0 && std::isfinite(v)) positive.push_back(v);
  typical_ = 0.0;
  if (!positive.empty()) {
    auto middle = positive.begin() + std::ptrdiff_t(positive.size() / 2);
    std::nth_element(positive.begin(), middle, positive.end());
    typical_ = kTypicalOverMedian * *middle;
  }
  for (int y = window_.y0; y < window_.y1; ++y)
    for (int x = window_.x0; x < window_.x1; ++x) {
      const int bx = x / kPilotBlock, by = y / kPilotBlock;
      double sum = 0.0;
      int n = 0;
      for (int v = std::max(by - 1, blocks_.y0); v <= std::min(by + 1, blocks_.y1 - 1); ++v)
        for (int u = std::max(bx - 1, blocks_.x0); u <= std::min(bx + 1, blocks_.x1 - 1); ++u) {
          double p = pilot_[blockIndex(u, v)];
          if (std::isfinite(p)) sum += p, ++n;
        }
      const double brightness = n > 0 ? sum / n : 0.0;
      double d = 1.0;
      if (typical_ > 0.0) d = brightness > 0.0 ? std::clamp(typical_ / brightness, 1.0, kMaxDarkness) : kMaxDarkness;
      darkness_[std::size_t(y - window_.y0) * std::size_t(window_.width()) + std::size_t(x - window_.x0)] = d;
    }
}

}  // namespace phosphor
