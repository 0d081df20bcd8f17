#include "core/render/materials/ior.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/render/materials/parameter_checks.h"

namespace phosphor {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// Clang 14 (the fuzz build) lacks C++20's aggregate deduction.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

double cauchy(const CauchyIor& c, double lambdaNm) {
  double x = 1.0 / (lambdaNm * 1e-3 * lambdaNm * 1e-3);  // 1/λ² in µm⁻²
  return c.a + x * (c.b + x * c.c);
}

double sellmeierSquared(const SellmeierIor& s, double lambdaNm) {
  double l2 = lambdaNm * 1e-3 * lambdaNm * 1e-3;  // λ² in µm²
  double n2 = 1.0;
  for (int i = 0; i < 3; ++i) n2 += s.b[i] * l2 / (l2 - s.c[i]);
  return n2;
}

double evalDesc(const IorDesc& desc, double lambdaNm) {
  return std::visit(Overloaded{
                        [](double n) { return n; },
                        [&](const CauchyIor& c) { return cauchy(c, lambdaNm); },
                        [&](const SellmeierIor& s) {
                          double n2 = sellmeierSquared(s, lambdaNm);
                          return n2 >= 0.0 ? std::sqrt(n2) : std::nan("");
                        },
                        [&](const SpectrumTable& t) { return t.eval(lambdaNm); },
                    },
                    desc);
}

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument("index of refraction: " + message);
}

// The wavelengths at which checking n ≥ 1 and finite is enough (see ior.h).
std::vector<double> checkpoints(const IorDesc& desc) {
  const double lo = kMaterialLambdaMinNm, hi = kMaterialLambdaMaxNm;
  std::vector<double> at = {lo, hi};
  if (const auto* t = std::get_if<SpectrumTable>(&desc)) {
    for (double l : t->wavelengths())
      if (l > lo && l < hi) at.push_back(l);
  } else if (const auto* c = std::get_if<CauchyIor>(&desc)) {
    if (c->c != 0.0) {  // vertex of A + B x + C x², x = 1/λ² (µm⁻²)
      double x = -c->b / (2.0 * c->c);
      if (x > 0.0) {
        double l = 1e3 / std::sqrt(x);
        if (l > lo && l < hi) at.push_back(l);
      }
    }
  } else if (std::holds_alternative<SellmeierIor>(desc)) {
    for (double l = lo + 0.5; l < hi; l += 0.5) at.push_back(l);
  }
  return at;
}

void validate(const IorDesc& desc) {
  const double lo = kMaterialLambdaMinNm, hi = kMaterialLambdaMaxNm;
  if (const auto* t = std::get_if<SpectrumTable>(&desc)) requireCoversMaterialRange(*t, "index of refraction");
  if (const auto* c = std::get_if<CauchyIor>(&desc)) {
    if (!std::isfinite(c->a) || !std::isfinite(c->b) || !std::isfinite(c->c))
      fail("Cauchy coefficients must be finite");
  }
  if (const auto* s = std::get_if<SellmeierIor>(&desc)) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(s->b[i]) || !std::isfinite(s->c[i])) fail("Sellmeier coefficients must be finite");
      double l2lo = lo * 1e-3 * lo * 1e-3, l2hi = hi * 1e-3 * hi * 1e-3;
      if (s->b[i] != 0.0 && s->c[i] >= l2lo && s->c[i] <= l2hi) {
        std::ostringstream m;
        m << "Sellmeier pole C" << i + 1 << " = " << s->c[i] << " µm² lies at "
          << 1e3 * std::sqrt(s->c[i]) << " nm, inside " << lo << "–" << hi << " nm";
        fail(m.str());
      }
    }
  }
  for (double l : checkpoints(desc)) {
    double n = evalDesc(desc, l);
    if (!(std::isfinite(n) && n >= 1.0)) {
      std::ostringstream m;
      m << "n(" << l << " nm) = " << n << "; n must be finite and ≥ 1 over " << lo << "–" << hi
        << " nm";
      fail(m.str());
    }
  }
}

bool isDispersive(const IorDesc& desc) {
  return std::visit(Overloaded{
                        [](double) { return false; },
                        [](const CauchyIor& c) { return c.b != 0.0 || c.c != 0.0; },
                        [](const SellmeierIor& s) {
                          return s.b[0] != 0.0 || s.b[1] != 0.0 || s.b[2] != 0.0;
                        },
                        [](const SpectrumTable& t) { return t.minValue() != t.maxValue(); },
                    },
                    desc);
}

}  // namespace

Ior::Ior(const IorDesc& desc) : desc_(desc) {
  validate(desc_);
  dispersive_ = isDispersive(desc_);
}

double Ior::eval(double lambdaNm) const {
  // NaN maps to the lower end rather than propagating into Fresnel.
  double l = lambdaNm >= kMaterialLambdaMinNm ? std::min(lambdaNm, kMaterialLambdaMaxNm)
                                              : kMaterialLambdaMinNm;
  return evalDesc(desc_, l);
}

}  // namespace phosphor
