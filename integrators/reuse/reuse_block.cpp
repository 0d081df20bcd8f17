#include "reuse_block.h"

#include <cmath>
#include <variant>

#include "core/render/frame.h"
#include "core/render/shared/sampling.h"

namespace phosphor {

bool ReuseBlock::visible(const ReuseVertices& from, const ReuseVertices& to) const {
  return scene_.visible({from.x, from.xGeometricNormal, from.xError, from.xPrimitive},
                        {to.y, to.yGeometricNormal, to.yError, to.yPrimitive});
}

void ReuseBlock::gather(std::span<const ReuseVertices> px, const WavelengthSample& lambda,
                        std::span<LaneSpectrum> radiance, ReuseBlockScratch& scratch, PathStats& stats) const {
  const std::size_t n = px.size();
  // Denominators: Σ_l p(y_k | x_l) V(x_l, y_k), one per sample, with the
  // visibility kept for the numerators (the same pairs).
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0.0;
    for (std::size_t l = 0; l < n; ++l) {
      double p = px[k].secondary ? reuseTechniquePdf(px[l], px[k]) : 0.0;
      bool v = false;
      if (p > 0.0) {
        v = l == k;
        if (!v) {
          ++stats.rays;
          v = visible(px[l], px[k]);
        }
      }
      scratch.visible[l * n + k] = v;
      if (v) sum += p;
    }
    scratch.inverseDensity[k] = sum > 0.0 ? 1.0 / sum : 0.0;
  }

  for (std::size_t i = 0; i < n; ++i) {
    if (!px[i].primary) continue;
    const auto* diffuse = std::get_if<DiffuseMaterial>(&scene_.materials()[px[i].xMaterial].model());
    if (!diffuse) continue;  // the tracer marks diffuse primaries only
    // R(λ) at x_i once; f_s cos θ = R |cos θ| / π for every direction the
    // technique pdf admits.
    LaneSpectrum reflectance = diffuse->reflectance(ShadingPoint{px[i].xUv}, lambda);
    LaneSpectrum gathered(0.0);
    for (std::size_t k = 0; k < n; ++k) {
      if (scratch.inverseDensity[k] == 0.0 || !scratch.visible[i * n + k]) continue;
      // p(y_k | x_i) = |cos θ_x| / π · G', so g_i / p(y_k | x_i) = R: the
      // contribution is R · suffix · p(y_k | x_i) / Σ_l p(y_k | x_l).
      double own = reuseTechniquePdf(px[i], px[k]);
      gathered += px[k].suffix * (own * scratch.inverseDensity[k]);
    }
    gathered *= reflectance;
    if (!gathered.isFinite()) {
      ++stats.nonFinite;
      continue;
    }
    radiance[i] += gathered;
  }
}

void ReuseBlock::weights(std::span<const ReuseVertices> px, int sample, const ReuseBlockScratch& scratch,
                         std::span<double> out) {
  const std::size_t n = px.size(), k = std::size_t(sample);
  for (std::size_t l = 0; l < n; ++l)
    out[l] = scratch.visible[l * n + k] ? reuseTechniquePdf(px[l], px[k]) * scratch.inverseDensity[k] : 0.0;
}

}  // namespace phosphor
