// libFuzzer target: the spectrum CSV reader, and what the renderer builds
// from an accepted table (its integral and its wavelength distribution).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_expect.h"
#include "spectral/piecewise_quadratic_distribution.h"
#include "spectral/spectrum_csv.h"
#include "spectral/spectrum_integral.h"

using namespace phosphor;

namespace {

void checkAcceptedTable(const SpectrumTable& t, bool allowNegative) {
  fuzz::expect(t.size() >= 2, "a table has at least two rows");
  auto lambda = t.wavelengths();
  auto value = t.values();
  for (std::size_t i = 0; i < t.size(); ++i) {
    fuzz::expect(std::isfinite(lambda[i]) && std::isfinite(value[i]), "every cell is finite");
    fuzz::expect(i == 0 || lambda[i] > lambda[i - 1], "wavelengths strictly increase");
    fuzz::expect(allowNegative || value[i] >= 0.0, "no negative value unless allowed");
  }
  double mid = 0.5 * (t.minLambda() + t.maxLambda());
  fuzz::expect(std::isfinite(t.eval(mid)), "eval inside the table is finite");
  fuzz::expect(t.eval(t.maxLambda() + 1.0) == 0.0, "eval outside the table is zero");
  if (allowNegative || !(t.maxValue() > 0.0)) return;

  const SpectrumTable* factor[] = {&t};
  double integral = integrateProduct(factor);
  // A table of finite values can still integrate past the double range
  // (values near 1e308 over hundreds of nm); that is the only excuse.
  if (!std::isfinite(integral)) return;
  fuzz::expect(integral >= 0.0, "the integral of a non-negative table is non-negative");

  // The reader's promise to the wavelength sampler: any accepted emission
  // table with positive mass can be sampled, and every sample has positive
  // density inside the table's range.
  if (!(integral > 0.0)) return;
  auto d = PiecewiseQuadraticDistribution::fromTable(t);
  for (double u : {0.0, 0.25, 0.5, 0.75, 0.999999}) {
    double x = d.sample(u);
    fuzz::expect(std::isfinite(x) && x >= t.minLambda() && x <= t.maxLambda(), "samples lie in the table");
    double p = d.pdf(x);
    fuzz::expect(std::isfinite(p) && p > 0.0, "samples have positive, finite density");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  for (bool allowNegative : {false, true}) {
    SpectrumCsvOptions options;
    options.allowNegative = allowNegative;
    fuzz::readExpectingOnlyInputErrors([&] {
      SpectrumFile file = parseSpectrumCsv(text, "fuzz.csv", options);
      fuzz::expect(file.tables.size() == file.columns.size() && !file.tables.empty(),
                   "one table per value column");
      for (const SpectrumTable& t : file.tables) checkAcceptedTable(t, allowNegative);
    });
  }
  return 0;
}
