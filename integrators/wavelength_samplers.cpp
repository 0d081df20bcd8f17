#include "wavelength_samplers.h"

#include <algorithm>
#include <stdexcept>

#include "spectral/spectrum_integral.h"

namespace phosphor {

PiecewiseQuadraticDistribution makeCmisDistribution(const Sensor& sensor, const LightSet& lights,
                                                    double epsilon) {
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) throw std::invalid_argument("cmis epsilon must be in [0, 1]");
  const double lo = sensor.minLambda(), hi = sensor.maxLambda();
  // ∫ [Σ_l Φ_l] S = Σ_l factor_l Σ_c ∫ T_l s_c / ∫ s_c, exactly.
  double lightMass = 0.0;
  double sensorMass = 0.0;  // ∫ S = Σ_c w_c
  for (const SensorChannel& c : sensor.channels()) sensorMass += c.pdfWeight;
  for (std::size_t l = 0; l < lights.size(); ++l)
    for (const SensorChannel& c : sensor.channels())
      lightMass += c.pdfWeight * lights.powerFactorOf(l) * integrateProduct(lights.emissionTable(l), c.response) /
                   c.integral;
  double wLight = lightMass > 0.0 ? (1.0 - epsilon) / lightMass : 0.0;
  double wSensor = lightMass > 0.0 ? epsilon / sensorMass : 1.0 / sensorMass;

  std::vector<double> x = sensor.breakpoints();
  for (std::size_t l = 0; l < lights.size(); ++l)
    for (double v : lights.emissionTable(l).wavelengths()) x.push_back(v);
  x.push_back(lo);
  x.push_back(hi);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  x.erase(std::remove_if(x.begin(), x.end(), [&](double v) { return v < lo || v > hi; }), x.end());

  // Sum of products of piecewise-linear tables: quadratic between breakpoints.
  auto f = [&](double lambda) {
    double s = sensor.envelope(lambda);
    if (s <= 0.0) return 0.0;
    double phi = 0.0;
    for (std::size_t l = 0; l < lights.size(); ++l) phi += lights.power(l, lambda);
    return wLight * phi * s + wSensor * s;
  };
  return PiecewiseQuadraticDistribution(std::move(x), f);
}

WavelengthDistribution makeWavelengthSampler(WavelengthSampling kind, const Sensor& sensor, const LightSet& lights,
                                             double epsilon) {
  switch (kind) {
    case WavelengthSampling::kHero:
      return WavelengthDistribution{UniformWavelengths(sensor.minLambda(), sensor.maxLambda())};
    case WavelengthSampling::kVisible: {
      // The fixed pdf, restricted to where the sensor responds.
      double lo = std::max(360.0, sensor.minLambda()), hi = std::min(830.0, sensor.maxLambda());
      return WavelengthDistribution{VisibleWavelengths(lo, hi)};
    }
    case WavelengthSampling::kCmis:
      break;
  }
  return WavelengthDistribution{makeCmisDistribution(sensor, lights, epsilon)};
}

}  // namespace phosphor
