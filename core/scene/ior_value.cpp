#include "core/scene/ior_value.h"

#include <cmath>

#include "core/scene/params/param_range.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

// The first wavelength (1 nm steps over 360–830 nm) where n is not finite
// and positive, or 0 if there is none.
template <typename Ior>
double firstBadWavelength(const Ior& ior) {
  for (double l = kVisibleStart; l <= kVisibleEnd; l += 1.0) {
    double n = evalIor(ior, l);
    if (!(std::isfinite(n) && n > 0.0)) return l;
  }
  return 0.0;
}

}  // namespace

double evalIor(const CauchyIor& ior, double lambdaNm) {
  double l2 = (lambdaNm * 1e-3) * (lambdaNm * 1e-3);  // µm²
  return ior.a + ior.b / l2 + ior.c / (l2 * l2);
}

double evalIor(const SellmeierIor& ior, double lambdaNm) {
  double l2 = (lambdaNm * 1e-3) * (lambdaNm * 1e-3);
  double n2 = 1.0;
  for (int i = 0; i < 3; ++i) n2 += ior.b[i] * l2 / (l2 - ior.c[i]);
  return n2 > 0.0 ? std::sqrt(n2) : NAN;
}

IorDesc parseIor(const ParamValue& value, const SpectrumResolver& spectra) {
  if (value.isNumber()) return numberIn(value, kPositive);
  if (!value.isObject())
    value.failKind("an index of refraction (a number, or an object with cauchy, sellmeier or table)");
  ParamSet object = value.asObject();
  std::string form = object.requireOneOf({"cauchy", "sellmeier", "table"});
  IorDesc result;
  if (form == "cauchy") {
    ParamValue terms = object.require("cauchy");
    if (!terms.isArray() || (terms.size() != 2 && terms.size() != 3))
      terms.fail(terms.label() + " must be [A, B] or [A, B, C] (λ in µm)");
    std::vector<double> t = terms.asNumbers();
    CauchyIor cauchy{t[0], t[1], t.size() == 3 ? t[2] : 0.0};
    if (double bad = firstBadWavelength(cauchy))
      terms.fail(terms.label() + ": the Cauchy formula gives n = " + formatNumber(evalIor(cauchy, bad)) +
                 " at " + formatNumber(bad) + " nm; n must be positive over 360-830 nm");
    result = cauchy;
  } else if (form == "sellmeier") {
    ParamSet terms = object.requireObject("sellmeier");
    SellmeierIor sellmeier;
    std::vector<double> b = terms.require("B").asNumbers(3);
    ParamValue cValue = terms.require("C");
    std::vector<double> c = cValue.asNumbers(3);
    for (int i = 0; i < 3; ++i) {
      sellmeier.b[i] = b[i];
      sellmeier.c[i] = numberIn(cValue.at(i), kNonNegative);
      double resonance = std::sqrt(c[i]) * 1e3;  // nm
      if (b[i] != 0.0 && resonance >= kVisibleStart && resonance <= kVisibleEnd)
        cValue.at(i).fail(cValue.at(i).label() + " = " + formatNumber(c[i]) +
                          " µm² puts a resonance at " + formatNumber(resonance) +
                          " nm, inside 360-830 nm (C is in µm², not nm²)");
    }
    if (double bad = firstBadWavelength(sellmeier))
      terms.fail("the Sellmeier formula gives n² <= 0 at " + formatNumber(bad) +
                 " nm; n must be real and positive over 360-830 nm");
    result = sellmeier;
  } else {
    ParamValue tableValue = object.require("table");
    SpectrumTable table = spectra.resolve(tableValue, SpectrumRole::kOpticalConstant);
    if (!(table.minValue() > 0.0))
      tableValue.fail(tableValue.label() + ": an index of refraction must be positive, but '" +
                      table.name() + "' reaches " + formatNumber(table.minValue()));
    result = std::move(table);
  }
  object.finish();
  return result;
}

}  // namespace phosphor
