#include "rgb_upsampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spectrum_integral.h"

namespace phosphor {
namespace {

constexpr int kNodes = 471;  // 360, 361, ..., 830 nm
constexpr double kSpan = RgbUpsampler::kEnd - RgbUpsampler::kStart;

double sigmoid(double x) {
  if (std::isinf(x)) return x > 0 ? 1.0 : 0.0;
  return 0.5 + x / (2.0 * std::sqrt(1.0 + x * x));
}
// ds/dx = ½ (1 + x²)^(−3/2)
double sigmoidDerivative(double x) {
  double q = 1.0 + x * x;
  return 0.5 / (q * std::sqrt(q));
}
double nodeT(int i) { return i / kSpan; }

double maxAbs(const Vector3d& v) {
  return std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
}

}  // namespace

double SigmoidPolynomial::eval(double lambdaNm) const {
  return sigmoid((c0 * lambdaNm + c1) * lambdaNm + c2);
}

RgbUpsampler::RgbUpsampler(const SpectrumTable& illuminant, const Sensor& observer,
                           const RgbPrimaries& primaries)
    : illuminant_(illuminant), observer_(observer) {
  white_ = chromaticity(relativeXyz(illuminant_, observer_));
  xyzToRgb_ = xyzToRgbMatrix(primaries, white_);

  // Exact integrals of hat_i × illuminant × observer channel: on every
  // interval between the union of all breakpoints each factor is linear, so
  // three-point Gauss-Legendre is exact (as in spectrum_integral.cpp).
  std::vector<const SpectrumTable*> tables = {&illuminant_};
  for (const SensorChannel& c : observer_.channels()) tables.push_back(&c.response);
  std::vector<double> x = unionBreakpoints(tables, kStart, kEnd);
  for (int i = 0; i < kNodes; ++i) x.push_back(kStart + i);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());

  std::vector<Vector3d> xyz(kNodes, Vector3d{});
  static const double kNode = std::sqrt(0.6);
  const double nodes[3] = {-kNode, 0.0, kNode}, weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  for (std::size_t j = 0; j + 1 < x.size(); ++j) {
    double half = 0.5 * (x[j + 1] - x[j]), mid = 0.5 * (x[j + 1] + x[j]);
    for (int q = 0; q < 3; ++q) {
      double lambda = mid + half * nodes[q];
      int i = std::clamp(static_cast<int>(std::floor(lambda - kStart)), 0, kNodes - 2);
      double u = lambda - (kStart + i), w = half * weights[q] * illuminant_.eval(lambda);
      for (int c = 0; c < 3; ++c) {
        double f = w * observer_.channels()[c].response.eval(lambda);
        xyz[i][c] += (1.0 - u) * f;
        xyz[i + 1][c] += u * f;
      }
    }
  }
  double yWhite = integrateProduct(illuminant_, observer_.channels()[1].response);
  if (!(yWhite > 0.0)) throw std::invalid_argument("illuminant has no luminance");
  weights_.resize(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    for (double& v : xyz[i]) v /= yWhite;
    weights_[i] = multiply(xyzToRgb_, xyz[i]);
  }
}

Vector3d RgbUpsampler::forward(const Coefficients& k) const {
  Vector3d rgb{};
  for (int i = 0; i < kNodes; ++i) {
    double t = nodeT(i), s = sigmoid((k.a * t + k.b) * t + k.c);
    for (int c = 0; c < 3; ++c) rgb[c] += weights_[i][c] * s;
  }
  return rgb;
}

// Levenberg-Marquardt on r(k) = rgb(k) − target, three equations in three
// unknowns: δ = −(JᵀJ + μ diag JᵀJ)⁻¹ Jᵀ r, μ shrunk on success and grown
// on failure. With μ → 0 this is Newton's method.
bool RgbUpsampler::solve(Coefficients& k, const Vector3d& target, double tolerance) const {
  auto residual = [&](const Coefficients& q) {
    Vector3d r = forward(q);
    for (int c = 0; c < 3; ++c) r[c] -= target[c];
    return r;
  };
  auto norm2 = [](const Vector3d& r) { return r[0] * r[0] + r[1] * r[1] + r[2] * r[2]; };
  Vector3d r = residual(k);
  double mu = 1e-3;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if (maxAbs(r) < tolerance) return true;
    Matrix3d jac{};  // jac[c][p] = ∂rgb_c / ∂k_p
    for (int i = 0; i < kNodes; ++i) {
      double t = nodeT(i), d = sigmoidDerivative((k.a * t + k.b) * t + k.c);
      const double basis[3] = {t * t, t, 1.0};
      for (int c = 0; c < 3; ++c)
        for (int p = 0; p < 3; ++p) jac[c][p] += weights_[i][c] * d * basis[p];
    }
    Matrix3d jtj{};
    Vector3d jtr{};
    for (int p = 0; p < 3; ++p) {
      for (int q = 0; q < 3; ++q)
        for (int c = 0; c < 3; ++c) jtj[p][q] += jac[c][p] * jac[c][q];
      for (int c = 0; c < 3; ++c) jtr[p] += jac[c][p] * r[c];
    }
    bool stepped = false;
    while (!stepped) {
      Matrix3d damped = jtj;
      for (int p = 0; p < 3; ++p) damped[p][p] *= 1.0 + mu;
      Vector3d delta;
      try {
        delta = multiply(inverse(damped), jtr);
      } catch (const std::invalid_argument&) {
        return false;
      }
      Coefficients next{k.a - delta[0], k.b - delta[1], k.c - delta[2]};
      Vector3d rNext = residual(next);
      if (std::isfinite(norm2(rNext)) && norm2(rNext) < norm2(r)) {
        k = next, r = rNext, mu = std::max(mu / 3.0, 1e-12), stepped = true;
      } else {
        mu *= 4.0;
        if (mu > 1e12) return false;
      }
    }
  }
  return maxAbs(r) < tolerance;
}

std::optional<RgbFit> RgbUpsampler::fitReflectance(const Vector3d& rgb, double tolerance) const {
  for (double v : rgb)
    if (!(std::isfinite(v) && v >= 0.0 && v <= 1.0))
      throw std::invalid_argument("RGB reflectance components must lie in [0, 1]");
  RgbFit fit;
  if (rgb == Vector3d{0.0, 0.0, 0.0} || rgb == Vector3d{1.0, 1.0, 1.0}) {
    double v = rgb[0];
    fit.reflectance = SpectrumTable::constant(v, kStart, kEnd, v > 0 ? "rgb white" : "rgb black");
    fit.polynomial.c2 = v > 0 ? INFINITY : -INFINITY;
    Vector3d back = rgbOfReflectance(fit.reflectance);
    fit.residual = maxAbs({back[0] - v, back[1] - v, back[2] - v});
    return fit;
  }

  // Start from the constant sigmoid with the same mean m: s = m where
  // x = y/√(1 − y²), y = 2m − 1. Walk the target from that grey to `rgb`,
  // halving the step whenever a solve fails.
  double m = (rgb[0] + rgb[1] + rgb[2]) / 3.0, y = 2.0 * m - 1.0;
  Vector3d grey{m, m, m};
  Coefficients k{0.0, 0.0, y / std::sqrt(1.0 - y * y)};
  double reached = 0.0, step = 1.0;
  while (reached < 1.0) {
    double next = std::min(1.0, reached + step);
    Vector3d target;
    for (int c = 0; c < 3; ++c) target[c] = grey[c] + next * (rgb[c] - grey[c]);
    Coefficients trial = k;
    if (solve(trial, target, next < 1.0 ? std::max(tolerance, 1e-7) : tolerance)) {
      k = trial, reached = next, step = std::min(1.0, 2.0 * step);
    } else {
      step *= 0.5;
      if (step < 1.0 / 1024.0) return std::nullopt;
    }
  }

  std::vector<double> lambda(kNodes), value(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    double t = nodeT(i);
    lambda[i] = kStart + i;
    value[i] = sigmoid((k.a * t + k.b) * t + k.c);
  }
  // x = a t² + b t + c with t = (λ − 360)/470, expanded in λ.
  double s = 1.0 / kSpan, l0 = kStart;
  fit.polynomial = {k.a * s * s, k.b * s - 2.0 * k.a * s * s * l0,
                    k.a * s * s * l0 * l0 - k.b * s * l0 + k.c};
  fit.reflectance = SpectrumTable(std::move(lambda), std::move(value), "rgb");
  Vector3d back = rgbOfReflectance(fit.reflectance);
  fit.residual = maxAbs({back[0] - rgb[0], back[1] - rgb[1], back[2] - rgb[2]});
  return fit;
}

Vector3d RgbUpsampler::rgbOfReflectance(const SpectrumTable& reflectance) const {
  Tristimulus xyz = reflectanceXyz(reflectance, illuminant_, observer_);
  return multiply(xyzToRgb_, Vector3d{xyz.X / 100.0, xyz.Y / 100.0, xyz.Z / 100.0});
}

}  // namespace phosphor
