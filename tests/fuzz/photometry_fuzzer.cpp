// libFuzzer target: the IES LM-63 and EULUMDAT readers (the same bytes
// through both), and what a luminaire takes from an accepted table: its
// flux, peak and bilinear intensity in any direction.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_expect.h"
#include "spectral/photometry/photometric_file.h"

using namespace phosphor;

namespace {

void checkAcceptedTable(const PhotometricTable& t) {
  fuzz::expect(!t.horizontalDeg.empty() && !t.verticalDeg.empty(), "a table has angles");
  fuzz::expect(t.candela.size() == t.horizontalDeg.size() * t.verticalDeg.size(), "one value per angle pair");
  for (std::size_t i = 1; i < t.verticalDeg.size(); ++i)
    fuzz::expect(t.verticalDeg[i] > t.verticalDeg[i - 1], "vertical angles increase");
  for (std::size_t i = 1; i < t.horizontalDeg.size(); ++i)
    fuzz::expect(t.horizontalDeg[i] > t.horizontalDeg[i - 1], "horizontal angles increase");
  for (double c : t.candela) fuzz::expect(std::isfinite(c) && c >= 0.0, "candela values are finite and >= 0");
  double flux = t.luminousFlux();
  fuzz::expect(std::isfinite(flux) && flux >= 0.0, "the flux is finite and >= 0");
  double peak = t.peak().candela;
  // Directions over the sphere, the poles and the seams included.
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j < 16; ++j) {
      double theta = 3.14159265358979 * i / 12, phi = 2 * 3.14159265358979 * j / 16;
      double v = t.intensity({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
      fuzz::expect(std::isfinite(v) && v >= 0.0 && v <= peak * (1 + 1e-12), "intensity is within [0, peak]");
    }
  fuzz::expect(t.intensity({0, 0, 0}) == 0.0, "a zero direction has no intensity");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::readExpectingOnlyInputErrors([&] { checkAcceptedTable(parseIesFile(text, "fuzz.ies").table); });
  fuzz::readExpectingOnlyInputErrors([&] { checkAcceptedTable(parseEulumdatFile(text, "fuzz.ldt").table); });
  return 0;
}
