#include "colorimetry.h"

#include <stdexcept>

#include "spectrum_integral.h"

namespace phosphor {
namespace {

const Sensor& requireObserver(const Sensor& observer) {
  if (observer.size() != 3)
    throw std::invalid_argument("sensor '" + observer.name() +
                                "' is not a tristimulus observer (needs 3 channels)");
  return observer;
}

const SpectrumTable& channel(const Sensor& s, int i) { return s.channels()[i].response; }

}  // namespace

Tristimulus relativeXyz(const SpectrumTable& source, const Sensor& observer) {
  requireObserver(observer);
  double y = integrateProduct(source, channel(observer, 1));
  if (!(y > 0.0))
    throw std::invalid_argument("spectrum '" + source.name() + "' has no luminance to normalise by");
  double k = 100.0 / y;
  return {k * integrateProduct(source, channel(observer, 0)), 100.0,
          k * integrateProduct(source, channel(observer, 2))};
}

Tristimulus reflectanceXyz(const SpectrumTable& reflectance, const SpectrumTable& illuminant,
                           const Sensor& observer) {
  requireObserver(observer);
  double y = integrateProduct(illuminant, channel(observer, 1));
  if (!(y > 0.0))
    throw std::invalid_argument("illuminant '" + illuminant.name() + "' has no luminance");
  double k = 100.0 / y;
  return {k * integrateProduct(reflectance, illuminant, channel(observer, 0)),
          k * integrateProduct(reflectance, illuminant, channel(observer, 1)),
          k * integrateProduct(reflectance, illuminant, channel(observer, 2))};
}

Tristimulus absoluteXyz(const SpectrumTable& spectrum, const Sensor& observer) {
  requireObserver(observer);
  return {kKm * integrateProduct(spectrum, channel(observer, 0)),
          kKm * integrateProduct(spectrum, channel(observer, 1)),
          kKm * integrateProduct(spectrum, channel(observer, 2))};
}

Chromaticity chromaticity(const Tristimulus& c) {
  double sum = c.X + c.Y + c.Z;
  if (!(sum > 0.0)) return {};
  return {c.X / sum, c.Y / sum};
}

}  // namespace phosphor
