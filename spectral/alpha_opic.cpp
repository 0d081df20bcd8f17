#include "alpha_opic.h"

#include <stdexcept>

#include "spectral/colorimetry.h"
#include "spectral/spectrum_integral.h"

namespace phosphor {

Sensor lightingSensor(const SpectrumCatalog& catalog) {
  return combineSensors({catalog.loadSensor("V"), catalog.loadSensor("alpha-opic")});
}

std::array<double, 5> alphaOpicDaylightEfficacy(const Sensor& lighting, const SpectrumCatalog& catalog) {
  SpectrumTable d65 = catalog.loadSpectrum("D65");
  int v = lighting.find("photopic");
  if (v < 0) throw std::invalid_argument("the lighting sensor has no photopic channel");
  double illuminance = kKm * integrateProduct(d65, lighting.channels()[v].response);
  std::array<double, 5> k{};
  for (std::size_t a = 0; a < k.size(); ++a) {
    int c = lighting.find(kAlphaOpicChannels[a]);
    if (c < 0) throw std::invalid_argument(std::string("the lighting sensor has no ") + kAlphaOpicChannels[a] + " channel");
    k[a] = integrateProduct(d65, lighting.channels()[c].response) / illuminance;
  }
  return k;
}

}  // namespace phosphor
