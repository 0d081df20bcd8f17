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
#include "integrators/light_group_channels.h"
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
  MeasureThread(const PathTracer& tracer, std::uint32_t seed, std::size_t channels, int batches)
      : PathThread(tracer, seed), sums(channels * std::size_t(batches)) {}

  std::vector<double> sums;  // per channel and batch, sums[c * batches + b]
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

void checkSensorBatches(int spp, int batches) {
  if (batches < 2)
    throw std::runtime_error(fmt::format("--batches must be at least 2 (a standard error needs two), found {}", batches));
  if (spp % batches == 0) return;
  int lower = spp / batches * batches, upper = lower + batches;
  throw std::runtime_error(fmt::format(
      "{} samples per sensor point do not split into {} equal batches (the standard error's independent "
      "randomisations): use a multiple of {} (such as {}{}), or other --batches",
      spp, batches, batches, lower > 0 ? fmt::format("{} or ", lower) : "", upper));
}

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
  // Each light group repeats every channel (light_group_channels.h).
  if (groupBlockCount(scene) > 0) {
    res.groups = scene.lightGroups();
    const std::size_t combined = res.channels.size();
    for (const std::string& g : res.groups)
      for (std::size_t c = 0; c < combined; ++c) {
        res.channels.push_back(groupChannelName(g, res.channels[c]));
        res.units.push_back(res.units[c]);
      }
  }
  res.readings = layOut(sensors, res.grids);
  res.spp = o.sppOverride > 0 ? o.sppOverride : sensors.spp;
  checkSensorBatches(res.spp, o.batches);
  res.batches = o.batches;
  res.wavelengths = nameOf(o.wavelengths);
  res.firstSample = o.firstSample;
  res.seed = o.seed;
  res.settings = {{"maxDepth", std::to_string(o.path.maxDepth)},
                  {"branches", std::to_string(o.path.firstVertexBranches)},
                  {"dispersion", nameOf(o.path.dispersion)},
                  {"technique", nameOf(o.path.technique)},
                  {"cmisEpsilon", fmt::format("{}", o.cmisEpsilon)}};

  WavelengthDistribution wavelengths = makeWavelengthSampler(o.wavelengths, lighting, scene.lights(), o.cmisEpsilon,
                                                             scene.materials());
  PathTracer tracer(scene, o.path);
  const Material receiver = whiteReceiver();
  const std::size_t perGroup = lighting.size(), channels = res.channels.size();
  const int batches = o.batches;
  const double perBatch = double(res.spp / batches);
  tbb::enumerable_thread_specific<MeasureThread> threads(
      [&] { return MeasureThread(tracer, o.seed, channels, batches); });
  // No interrupt polling: a measurement writes no partial results.
  forEachItem(int(res.readings.size()), threads, [&](int i, MeasureThread& ts) {
    IrradianceReading& r = res.readings[std::size_t(i)];
    std::vector<double>& sums = ts.sums;
    std::fill(sums.begin(), sums.end(), 0.0);
    const SurfaceStart receiverStart = receiverAt(r.position, r.normal, receiver);
    for (int j = 0; j < res.spp; ++j) {
      const std::uint32_t s = o.firstSample + static_cast<std::uint32_t>(j);
      const std::uint32_t batch = s % std::uint32_t(batches);
      ts.sampler.start(i, kSensorRow, s / std::uint32_t(batches), batch);
      WavelengthSample lambda = wavelengths.sampleTuple(ts.sampler.next1D());
      LaneSpectrum l = tracer.trace(receiverStart, lambda, ts.sampler, ts.scratch, ts.stats);
      ts.weights->set(lighting, lambda, kPiD);  // E = π L_o of the white receiver
      ts.weights->apply(l, ts.values.data());
      if (!ts.scratch.groupRadiance.empty())
        ts.weights->applyGroups(ts.scratch.groupRadiance, perGroup, ts.values.data() + perGroup);
      for (std::size_t c = 0; c < channels; ++c) sums[c * std::size_t(batches) + batch] += ts.values[c];
    }
    r.samples = std::uint64_t(res.spp);
    r.batchMeans.resize(sums.size());
    for (std::size_t k = 0; k < sums.size(); ++k) r.batchMeans[k] = sums[k] / perBatch;
    meanAndErrorFromBatches(r, batches);
  });
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace phosphor
