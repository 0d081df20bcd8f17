#include "image_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "color_difference.h"

namespace phosphor {
namespace {

// The channels of X, Y, Z: the EXR layer names, else the bare ones.
std::optional<std::array<int, 3>> xyzChannels(const FloatImage& img) {
  for (const char* prefix : {"XYZ.", ""}) {
    std::array<int, 3> c = {img.channel(std::string(prefix) + "X"), img.channel(std::string(prefix) + "Y"),
                            img.channel(std::string(prefix) + "Z")};
    if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0) return c;
  }
  return std::nullopt;
}

}  // namespace

int FloatImage::channel(const std::string& name) const {
  auto it = std::find(channels.begin(), channels.end(), name);
  return it == channels.end() ? -1 : int(it - channels.begin());
}

ChannelErrors channelErrors(const FloatImage& a, int ca, const FloatImage& r, int cr) {
  ChannelErrors m;
  std::size_t n = a.pixelCount(), na = a.channels.size(), nr = r.channels.size();
  for (std::size_t p = 0; p < n; ++p) {
    double i = a.pixels[p * na + ca], ref = r.pixels[p * nr + cr];
    if (!std::isfinite(i) || !std::isfinite(ref)) {
      ++m.nonFinite;
      continue;
    }
    double d = i - ref;
    m.relMse += d * d / (ref * ref + 0.01);
    m.mse += d * d;
    m.smape += std::abs(d) / (std::abs(i) + std::abs(ref) + 0.01);
    m.mape += std::abs(d) / (std::abs(ref) + 0.01);
  }
  double count = double(n - std::size_t(m.nonFinite));
  if (count > 0) m.relMse /= count, m.mse /= count, m.smape /= count, m.mape /= count;
  return m;
}

std::optional<ColourErrors> colourErrors(const FloatImage& a, const FloatImage& r, std::optional<double> white) {
  std::optional<std::array<int, 3>> ca = xyzChannels(a), cr = xyzChannels(r);
  if (!ca || !cr) return std::nullopt;
  std::size_t n = a.pixelCount(), na = a.channels.size(), nr = r.channels.size();
  ColourErrors out;
  if (white) {
    out.whiteLuminance = *white;
  } else {
    std::vector<float> y;
    for (std::size_t p = 0; p < n; ++p)
      if (float v = r.pixels[p * nr + (*cr)[1]]; std::isfinite(v)) y.push_back(v);
    if (!y.empty()) {
      auto at = y.begin() + std::ptrdiff_t(0.99 * double(y.size() - 1));
      std::nth_element(y.begin(), at, y.end());
      out.whiteLuminance = *at;
    }
  }
  if (!(out.whiteLuminance > 0.0)) out.whiteLuminance = 1.0;  // a black reference: any white will do
  // The D65 white (CIE 15:2004, 2° observer), scaled to Y_w.
  const double wx = 0.95047 * out.whiteLuminance, wy = out.whiteLuminance, wz = 1.08883 * out.whiteLuminance;
  double sum = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const float* pa = &a.pixels[p * na];
    const float* pr = &r.pixels[p * nr];
    double xa = pa[(*ca)[0]], ya = pa[(*ca)[1]], za = pa[(*ca)[2]];
    double xr = pr[(*cr)[0]], yr = pr[(*cr)[1]], zr = pr[(*cr)[2]];
    if (!(std::isfinite(xa) && std::isfinite(ya) && std::isfinite(za) && std::isfinite(xr) && std::isfinite(yr) &&
          std::isfinite(zr))) {
      ++out.nonFinite;
      continue;
    }
    sum += ciede2000(labFromXyz(xr, yr, zr, wx, wy, wz), labFromXyz(xa, ya, za, wx, wy, wz));
  }
  double count = double(n - std::size_t(out.nonFinite));
  out.meanDeltaE2000 = count > 0 ? sum / count : 0.0;
  return out;
}

}  // namespace phosphor
