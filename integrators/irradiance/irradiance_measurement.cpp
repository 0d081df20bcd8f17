#include "irradiance_measurement.h"

#include <fmt/core.h>
#include <oneapi/tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/render/shared/sampling.h"
#include "core/render/surface_point.h"
#include "integrators/path/path_thread.h"
#include "integrators/path/path_tracer.h"
#include "integrators/tile_loop.h"
#include "integrators/wavelength_samplers.h"
#include "spectral/alpha_opic.h"

namespace phosphor {
namespace {

constexpr int kSensorRow = -7;  // the sampler's pixel row for sensors: no camera pixel has it

// The virtual receiver: white Lambertian, so its outgoing radiance is E / π.
Material whiteReceiver() {
  MaterialDesc d;
  d.name = "sensor receiver";
  d.model = DiffuseDesc{SpectrumTable::constant(1.0, 100.0, 10000.0, "white"), std::nullopt};
  return makeMaterial(d);
}

// The receiver at a sensor point, where its paths start, seen along its normal.
SurfaceStart receiverAt(const Vec3& position, const Vec3& normal, const Material& receiver) {
  SurfaceStart start;
  start.hit.position = position;
  start.hit.geometricNormal = start.hit.shadingNormal = normal;
  // No surface lies under a virtual receiver, but one may lie at it (a
  // sensor placed on a desk top): its rays start off by the coordinates'
  // rounding scale, as a surface point's would, so that such a sensor
  // measures the side its normal faces. Relative, never absolute: a fixed
  // floor (5 µm) made a sensor 5 µm under a 0.5 mm lamp read above πL.
  start.hit.positionError = coordinateError(position);
  start.material = &receiver;
  start.wo = normal;
  return start;
}

struct MeasureThread : PathThread {
  MeasureThread(const PathTracer& tracer, std::uint32_t seed, std::size_t channels)
      : PathThread(tracer, seed), mean(channels), m2(channels) {}

  std::vector<double> mean, m2;  // Welford's running mean and squared deviations, per channel
};

std::vector<IrradianceReading> layOut(const IrradianceSensorsDesc& s, std::vector<IrradianceGrid>& grids) {
  std::vector<IrradianceReading> readings;
  for (const IrradiancePointDesc& p : s.points) {
    IrradianceReading r;
    r.sensor = p.name;
    r.position = p.position;
    r.normal = p.normal;
    readings.push_back(r);
  }
  for (const IrradianceGridDesc& g : s.grids) {
    grids.push_back({g.name, g.rows, g.columns, readings.size()});
    std::vector<Vec3> points = g.points();
    for (std::size_t i = 0; i < points.size(); ++i) {
      IrradianceReading r;
      r.sensor = g.name;
      r.row = int(i) / g.columns;
      r.column = int(i) % g.columns;
      r.position = points[i];
      r.normal = g.normal;
      readings.push_back(r);
    }
  }
  return readings;
}

}  // namespace

IrradianceResults measureIrradiance(const Scene& scene, const SceneDescription& desc, const SpectrumCatalog& catalog,
                                    const IrradianceOptions& o) {
  const IrradianceSensorsDesc& sensors = desc.sensors;
  if (sensors.empty()) throw std::runtime_error(desc.file.string() + ": the scene has no sensors");
  auto start = std::chrono::steady_clock::now();
  Sensor lighting = lightingSensor(catalog);
  if (sensors.spectralBins > 0)
    lighting = withSpectralBins(lighting, sensors.spectralBins, sensors.spectralLo, sensors.spectralHi);
  if (lighting.size() > kMaxSensorChannels) throw std::runtime_error("too many sensor channels");

  IrradianceResults res;
  res.daylightEfficacy = alphaOpicDaylightEfficacy(lighting, catalog);
  res.photopicChannel = lighting.find("photopic");
  for (int a = 0; a < 5; ++a) res.alphaOpicChannel[a] = lighting.find(kAlphaOpicChannels[a]);
  for (const SensorChannel& c : lighting.channels()) {
    bool bin = c.name.rfind("S0.", 0) == 0;
    res.channels.push_back(c.name == "photopic" ? "illuminance" : c.name);
    res.units.push_back(c.name == "photopic" ? "lx" : bin ? "W/m^2/nm" : "W/m^2");
  }
  res.readings = layOut(sensors, res.grids);
  res.spp = o.sppOverride > 0 ? o.sppOverride : sensors.spp;
  res.wavelengths = nameOf(o.wavelengths);
  res.firstSample = o.firstSample;
  res.seed = o.seed;
  res.settings = {{"maxDepth", std::to_string(o.path.maxDepth)},
                  {"dispersion", nameOf(o.path.dispersion)},
                  {"technique", nameOf(o.path.technique)},
                  {"cmisEpsilon", fmt::format("{}", o.cmisEpsilon)}};

  WavelengthDistribution wavelengths = makeWavelengthSampler(o.wavelengths, lighting, scene.lights(), o.cmisEpsilon);
  PathTracer tracer(scene, o.path);
  const Material receiver = whiteReceiver();
  const std::size_t channels = lighting.size();
  tbb::enumerable_thread_specific<MeasureThread> threads([&] { return MeasureThread(tracer, o.seed, channels); });
  // No interrupt polling: a measurement writes no partial results.
  forEachItem(int(res.readings.size()), threads, [&](int i, MeasureThread& ts) {
    IrradianceReading& r = res.readings[std::size_t(i)];
    std::vector<double>& mean = ts.mean;
    std::vector<double>& m2 = ts.m2;
    std::fill(mean.begin(), mean.end(), 0.0);
    std::fill(m2.begin(), m2.end(), 0.0);
    const SurfaceStart receiverStart = receiverAt(r.position, r.normal, receiver);
    for (int s = 0; s < res.spp; ++s) {
      ts.sampler.start(i, kSensorRow, o.firstSample + static_cast<std::uint32_t>(s));
      WavelengthSample lambda = wavelengths.sampleTuple(ts.sampler.next1D());
      LaneSpectrum l = tracer.trace(receiverStart, lambda, ts.sampler, ts.scratch, ts.stats);
      ts.weights->set(lighting, lambda, kPiD);  // E = π L_o of the white receiver
      ts.weights->apply(l, ts.values.data());
      for (std::size_t c = 0; c < channels; ++c) {  // Welford
        double d = ts.values[c] - mean[c];
        mean[c] += d / double(s + 1);
        m2[c] += d * (ts.values[c] - mean[c]);
      }
    }
    r.samples = std::uint64_t(res.spp);
    r.mean = mean;
    r.standardError.resize(channels);
    for (std::size_t c = 0; c < channels; ++c)
      r.standardError[c] = res.spp > 1 ? std::sqrt(m2[c] / double(res.spp - 1) / double(res.spp)) : 0.0;
  });
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace phosphor
