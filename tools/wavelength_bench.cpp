// phosphor_wavelength_bench: what drawing a path's wavelength tuple costs
// with a scene's own cmis pdf (issue 19), one lane at a time against the
// lanes inverted in lockstep (PiecewiseQuadraticDistribution::sampleWithPdf
// on an array), on one thread. Every tuple must be the same either way,
// bit for bit; the bench exits 2 if one is not.
//
// A benchmark, not part of the renderer.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <array>
#include <chrono>
#include <cstdlib>

#include "builtin_catalog.h"
#include "core/render/scene.h"
#include "core/scene/scene_parser.h"
#include "integrators/wavelength_samplers.h"

namespace phosphor {
namespace {

using Tuple = std::array<PiecewiseQuadraticDistribution::Sample, kLanes>;

// Best of `repeat` timings of `tuples` tuples, in ns per tuple; `draw`
// fills one tuple from its lane values.
template <typename Draw>
double timePerTuple(long tuples, int repeat, Draw draw) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    double u = 0.0, checksum = 0.0;
    auto start = std::chrono::steady_clock::now();
    for (long i = 0; i < tuples; ++i) {
      u += 0.6180339887498949;  // golden-ratio steps: spread, and not a table's order
      if (u >= 1.0) u -= 1.0;
      Tuple t;
      draw(WavelengthDistribution::laneValues(u), t);
      checksum += t[0].pdf;
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!(checksum > 0.0)) std::abort();  // keeps the loop; a positive pdf is always returned
    best = std::min(best, s);
  }
  return best / double(tuples) * 1e9;
}

}  // namespace
}  // namespace phosphor

int main(int argc, char** argv) {
  using namespace phosphor;
  CLI::App app{"Cost of a path's wavelength tuple from a scene's cmis pdf: one lane at a time or in lockstep"};
  std::string file;
  long tuples = 5000000;
  int repeat = 5;
  app.add_option("scene", file, "scene file")->required()->check(CLI::ExistingFile);
  app.add_option("--tuples", tuples, "tuples per timing (default 5000000)")->check(CLI::Range(1L, 1000000000L));
  app.add_option("--repeat", repeat, "timings per method; the fastest is reported (default 5)")
      ->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);
  try {
    const SpectrumCatalog& catalog = builtinCatalog();
    Scene scene(parseSceneFile(file, catalog), catalog);
    const PiecewiseQuadraticDistribution d =
        makeCmisDistribution(scene.sensor(), scene.lights(), kDefaultCmisEpsilon, scene.materials());
    // Same tuples either way, checked over one timing's worth of them.
    long differ = 0;
    double u = 0.0;
    for (long i = 0; i < tuples; ++i) {
      u += 0.6180339887498949;
      if (u >= 1.0) u -= 1.0;
      std::array<double, kLanes> uj = WavelengthDistribution::laneValues(u);
      Tuple together;
      d.sampleWithPdf(uj, together);
      for (int j = 0; j < kLanes; ++j) {
        auto alone = d.sampleWithPdf(uj[j]);
        differ += alone.x != together[j].x || alone.pdf != together[j].pdf;
      }
    }
    double oneAtATime = timePerTuple(tuples, repeat, [&](const std::array<double, kLanes>& uj, Tuple& t) {
      for (int j = 0; j < kLanes; ++j) t[j] = d.sampleWithPdf(uj[j]);
    });
    double lockstep = timePerTuple(tuples, repeat, [&](const std::array<double, kLanes>& uj, Tuple& t) {
      d.sampleWithPdf(uj, t);
    });
    // The lockstep code for processors without AVX2: each lane's search,
    // then the cubics solved in SSE2 pairs.
    double baseline = timePerTuple(tuples, repeat, [&](const std::array<double, kLanes>& uj, Tuple& t) {
      d.sampleWithPdf(uj, t, true);
    });
    fmt::print("{}: cmis pdf over {} nm, {} lanes, {} tuples, best of {}, one thread\n", file,
               d.maxValue() - d.minValue(), kLanes, tuples, repeat);
    fmt::print("| method | ns per tuple | over one lane at a time |\n| --- | --- | --- |\n");
    fmt::print("| one lane at a time | {:.1f} | 1.00 |\n", oneAtATime);
    fmt::print("| lanes in lockstep | {:.1f} | {:.2f} |\n", lockstep, lockstep / oneAtATime);
    fmt::print("| lanes in lockstep, without AVX2 | {:.1f} | {:.2f} |\n", baseline, baseline / oneAtATime);
    fmt::print("lanes that differ: {} of {}\n", differ, tuples * kLanes);
    return differ == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "phosphor_wavelength_bench: error: {}\n", e.what());
    return 1;
  }
}
