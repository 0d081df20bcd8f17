#pragma once
// The one place that divides by the wavelength pdf (DESIGN.md §1-§3).
//
// An integrator traces one path for the lane tuple λ_0..λ_{n-1} and returns
// per lane j the MIS-weighted radiance R_j = Σ_events f(x̄, λ_j) / Σ_{t,k}
// p_t(x̄ | λ_k) (DESIGN.md §3, without the sensor and wavelength factors).
// The pixel's estimate of channel c is then
//
//     I_c = exposure · scale · Σ_j s_c(λ_j) R_j / p(λ_j)
//
// where scale is the sensor's unit factor (K_m for the CIE observers, so
// that Y is in cd/m²; see Sensor::scale).
//
// with lanes where p(λ_j) = 0 or s_c(λ_j) = 0 contributing exactly 0.

#include <array>
#include <vector>

#include "core/render/shared/lane_spectrum.h"
#include "spectral/sensor.h"
#include "spectral/spectrum_table_lanes.h"
#include "spectral/wavelength_distribution.h"

namespace phosphor {

// Colour and extra channels, plus up to a few hundred spectral bins.
inline constexpr std::size_t kMaxSensorChannels = 512;

// s_c(λ_j) / p(λ_j) for every channel and lane of one path. One instance
// per thread, refilled per path by set(): it holds room for hundreds of
// spectral bins, which must not be built (or zeroed) per sample.
struct SensorLaneWeights {
  std::array<LaneSpectrum, kMaxSensorChannels> weight;
  std::size_t channels = 0;

  void set(const Sensor& sensor, const WavelengthSample& lambda, double exposure) {
    channels = sensor.size();
    const std::vector<SensorChannel>& ch = sensor.channels();
    // A lane outside the pdf's support weighs 0 on every channel; its pdf
    // is replaced by 1 so that the channel loops never divide by zero.
    std::array<double, kLanes> p;
    std::array<bool, kLanes> live;
    for (int j = 0; j < kLanes; ++j) {
      live[j] = lambda.pdf[j] > 0.0;
      p[j] = live[j] ? lambda.pdf[j] : 1.0;
    }
    if (sensor.sharedGrid()) {
      // One interval search per lane serves every channel (X, Y, Z); the
      // loops run channel by channel, so that each table is read once. A
      // lane outside the support has no position, so its value is 0 and,
      // with k finite and p = 1, so is its weight.
      LanePositions at;
      locateLanes(ch[0].response, lambda.lambda, live, at);
      for (std::size_t c = 0; c < channels; ++c) {
        const double k = exposure * sensor.scale() * ch[c].scale;
        std::array<double, kLanes> value;
        valueLanes(ch[c].response, at, value);
        for (int j = 0; j < kLanes; ++j) weight[c][j] = k * value[j] / p[j];
      }
      return;
    }
    for (std::size_t c = 0; c < channels; ++c) {
      const SpectrumTable& response = ch[c].response;
      const double k = exposure * sensor.scale() * ch[c].scale;
      for (int j = 0; j < kLanes; ++j) weight[c][j] = live[j] ? k * response.eval(lambda.lambda[j]) / p[j] : 0.0;
    }
  }

  // Writes I_c for every channel into out[0 .. channels).
  void apply(const LaneSpectrum& radiance, double* out) const {
    for (std::size_t c = 0; c < channels; ++c) out[c] = (weight[c] * radiance).sum();
  }

  // Light groups (integrators/light_group_channels.h): I_c of group g's
  // radiance into out[g · perGroup + c] for the first perGroup channels.
  void applyGroups(const std::vector<LaneSpectrum>& groups, std::size_t perGroup, double* out) const {
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t c = 0; c < perGroup; ++c) out[g * perGroup + c] = (weight[c] * groups[g]).sum();
  }
};

}  // namespace phosphor
