#include "path_walk.h"

#include <algorithm>
#include <cmath>

#include "integrators/path/roulette_boost.h"

namespace phosphor {
namespace {

LaneSpectrum applied(const LaneMatrix& t, const LaneSpectrum& c) {
  LaneSpectrum r(0.0);
  for (int k = 0; k < kLanes; ++k)
    for (int m = 0; m < kLanes; ++m) r[k] += t[k][m] * c[m];
  return r;
}

LaneMatrix product(const LaneMatrix& a, const LaneMatrix& b) {
  LaneMatrix r;
  for (int k = 0; k < kLanes; ++k) {
    r[k] = LaneSpectrum(0.0);
    for (int m = 0; m < kLanes; ++m)
      for (int n = 0; n < kLanes; ++n) r[k][n] += a[k][m] * b[m][n];
  }
  return r;
}

}  // namespace

PathWalk::PathWalk(const WavelengthSample& camera, const LightSet& lights, PathScratch& scratch)
    : camera_(camera), lights_(lights), scratch_(scratch), tuple_(&camera) {
  lights_.evaluate(camera, scratch_.powers);
  scratch_.reflectances.newTuple();
  for (LaneSpectrum& g : scratch_.groupRadiance) g = LaneSpectrum(0.0);  // empty with one light group
}

const LaneSpectrum* PathWalk::reflectance(const Material& material, int materialIndex) {
  const SpectrumTable* t = materialIndex >= 0 ? material.reflectanceTable() : nullptr;
  return t ? scratch_.reflectances.at(std::size_t(materialIndex), *t, *tuple_) : nullptr;
}

// Every term goes to the sink, and a pixel's also to its light's group.
void PathWalk::contribute(std::size_t light, const LaneSpectrum& term) {
  LaneSpectrum camera = (shifted_ ? applied(toCamera_, term) : term) * share_;
  *sink_ += camera;
  if (!scratch_.groupRadiance.empty() && sink_ == &radiance_)
    scratch_.groupRadiance[lights_.groupOf(light)] += camera;
}

void PathWalk::addEmission(const SurfaceHit& hit, bool lightSampling, double lightShare) {
  float cosLight = -glm::dot(hit.geometricNormal, direction_);
  LaneSpectrum le = lights_.emittedRadiance(hit.light, cosLight, direction_, scratch_.powers);
  if (le.isZero()) return;
  LaneSpectrum denominator = pi_;
  if (lightSampling)
    denominator += piBefore_ * lights_.pdfOfHit(hit.light, vertex_, hit.distance, cosLight, scratch_.powers) * lightShare;
  double sum = denominator.sum();
  if (sum > 0.0) contribute(std::size_t(hit.light), beta_ * le * (1.0 / sum));
}

void PathWalk::addLightSample(const LightSample& ls, const LaneSpectrum& f,
                              const std::optional<LaneSpectrum>& bsdfPdf) {
  LaneSpectrum pTechniques = ls.selection * ls.pdfSolidAngle;
  if (bsdfPdf) pTechniques += *bsdfPdf;
  double sum = (pi_ * pTechniques).sum();
  if (sum > 0.0) contribute(ls.light, beta_ * f * ls.emitted * (1.0 / sum));
}

bool PathWalk::advance(const std::optional<BsdfSample>& bs, const Frame& frame, const Vec3& ng,
                       const SurfacePoint& here, double uRoulette, int depth, const RouletteRule& roulette) {
  if (!bs) return false;
  Vec3 wiWorld = frame.toWorld(bs->wi);
  if (!sameSide(wiWorld, ng, bs->wi.z)) return false;
  piBefore_ = pi_;
  beta_ *= bs->f;
  pi_ *= bs->pdf;
  double scale = pi_.max();
  if (!(scale > 0.0) || !std::isfinite(scale)) return false;
  beta_ *= 1.0 / scale;
  pi_ *= 1.0 / scale;
  piBefore_ *= 1.0 / scale;
  lastDelta_ = bs->delta;

  // Russian roulette on a per-lane estimator weight m·beta_j / Σ pi, the
  // throughput a single-wavelength tracer would carry (m the lanes still
  // alive): the largest lane's, or the lanes' mean, Σ beta_j / Σ pi. The
  // mean gives four lanes the path lengths of one, and with the pixel's
  // boost (roulette_boost.h), which raises the weight where the pixel is
  // dark, it has less error at equal cost than the largest
  // (docs/performance.md, "Roulette on the lanes' mean, boosted twice as
  // much"). A branch's share stays out of it: each branch is rouletted as
  // the unsplit path would be.
  if (depth + 1 >= roulette.depth) {
    // Shifted, the camera lanes' throughput is toCamera · beta.
    const LaneSpectrum throughput = shifted_ ? prefixBeta_ * applied(toCamera_, beta_) : prefixBeta_ * beta_;
    const double pdfs = shifted_ ? prefixPi_.max() * pi_.sum() : (prefixPi_ * pi_).sum();
    double weight;
    if (roulette.weight == RouletteWeight::kLaneMean) {
      weight = throughput.sum() / pdfs;
    } else {
      int alive = kLanes;
      if (!shifted_) {
        alive = 0;
        for (int k = 0; k < kLanes; ++k) alive += pi_[k] > 0.0;
      }
      weight = alive * throughput.max() / pdfs;
    }
    double survive = std::min(0.95, weight * rouletteBoostFor(scratch_.pixelDarkness));
    if (!(uRoulette < survive)) return false;
    beta_ *= 1.0 / survive;
  }
  origin_ = offsetRayOrigin(here, wiWorld);
  direction_ = glm::normalize(wiWorld);
  vertex_ = here.position;
  return true;
}

bool PathWalk::shift(const WavelengthSample& excitation, const Fluorescence& kernel, double elastic) {
  double sum = pi_.sum();
  if (!(sum > 0.0)) return false;
  double closing = 1.0 / ((1.0 - elastic) * sum);
  LaneMatrix step;
  kernel.atLanes(excitation, *tuple_, step);  // κ(ν_n → λ_m)
  for (int m = 0; m < kLanes; ++m)
    for (int n = 0; n < kLanes; ++n) step[m][n] *= beta_[m] * closing / excitation.pdf[n];
  toCamera_ = shifted_ ? product(toCamera_, step) : step;
  shifted_ = true;
  shiftedTuple_ = excitation;
  tuple_ = &shiftedTuple_;
  lights_.evaluate(*tuple_, scratch_.powers);
  scratch_.reflectances.newTuple();
  beta_ = pi_ = LaneSpectrum(1.0);
  piBefore_ = LaneSpectrum(0.0);
  return true;
}

void PathWalk::keepHeroOnly() {
  for (int k = 1; k < kLanes; ++k) beta_[k] = pi_[k] = piBefore_[k] = 0.0;
}

void PathWalk::takeSuffix(LaneSpectrum* suffix) {
  prefixBeta_ = beta_;
  prefixPi_ = pi_;
  beta_ = pi_ = LaneSpectrum(1.0);
  piBefore_ = LaneSpectrum(0.0);
  sink_ = suffix;
  *sink_ = LaneSpectrum(0.0);
}

bool PathWalk::restart(const LaneSpectrum& beta, const LaneSpectrum& pi) {
  beta_ = beta;
  pi_ = pi;
  if (!shifted_) return false;
  shifted_ = false;
  tuple_ = &camera_;
  lights_.evaluate(camera_, scratch_.powers);
  scratch_.reflectances.newTuple();
  return true;
}

LaneSpectrum PathWalk::finish(PathStats& stats) {
  if (sink_ != &radiance_ && !sink_->isFinite()) {
    ++stats.nonFinite;
    *sink_ = LaneSpectrum(0.0);
  }
  if (!radiance_.isFinite()) {
    ++stats.nonFinite;
    for (LaneSpectrum& g : scratch_.groupRadiance) g = LaneSpectrum(0.0);
    return LaneSpectrum(0.0);
  }
  return radiance_;
}

}  // namespace phosphor
