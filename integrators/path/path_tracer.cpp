#include "path_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <variant>

#include "core/render/frame.h"
#include "integrators/wavelength_samplers.h"

namespace phosphor {

// The MIS bookkeeping (DESIGN.md §3, "Practicalities").
//
// Along the path we carry, per lane, two running products with a common
// scale M:
//
//   beta[j] = F_j / M     F_j = f(x̄_prefix, λ_j): BSDF values and cosines so far
//   pi[k]   = P_k / M     P_k = p(x̄_prefix | λ_k): the pdf with which hero λ_k
//                          would have sampled the same prefix
//
// Equation (3.1) only ever needs F_j / Σ P_k, in which M cancels, so after
// every bounce we rescale by M = max_k P_k: pi stays in [0, 1] and cannot
// overflow however long the path, and a lane whose pdf underflows to zero
// simply drops out of the denominator. The hero's own pi[0] is positive
// because the hero sampled the path.
//
// At a vertex, a contribution closes the path with technique t ∈ {light
// sample, BSDF sample}; its denominator is Σ_k pi[k] · (p_L(λ_k) + p_B(λ_k)),
// with p_L the light selection probability at λ_k times the solid-angle pdf
// of the point, and p_B the BSDF's pdf at λ_k. When a BSDF-sampled ray hits
// an emitter, pi already contains p_B; the light-sampling term uses the pi
// from before that bounce (piBefore, kept in the same scale). Delta events
// (specular bounces, point lights) have no competing technique.
//
// Technique::kBsdf and kNee (diagnostics) drop one technique: its terms
// leave every denominator, and the other stands alone where it can reach
// (delta lights stay with light sampling, emission after a delta bounce
// with BSDF sampling), so each still converges to the same image.
//
// Dispersion through a smooth dielectric gives p_B(λ_k) = 0 for k ≠ 0, and
// the formula then weights the hero alone, as it should; rough dispersive
// glass keeps every lane alive with its own pdf. DispersionMode::
// kTerminateSecondary instead kills the secondary lanes at the first vertex
// whose material disperses (smooth or rough), the mainstream alternative, so
// the two can be compared.

// Fluorescence (docs/fluorescence.md §2). At a fluorescent vertex the path
// takes the elastic term (the diffuse model, beta / P_e) or shifts: the
// prefix closes with A_m = beta_m / ((1 − P_e) Σ pi), a tuple of excitation
// wavelengths ν is drawn from the material's pdf g, and from then on every
// contribution c (in the new lanes) reaches the camera lanes through
// toCamera · c, with toCamera ← toCamera · diag(A) · K, K_mn = κ(ν_n → λ_m)
// / g(ν_n). The bookkeeping restarts at beta = pi = 1, and the vertex's
// re-emission lobe is a unit-albedo Lambertian (κ is in the map).

PathTracer::PathTracer(const Scene& scene, const PathSettings& settings) : scene_(scene), settings_(settings) {
  for (const Material& m : scene_.materials()) {
    excitation_.emplace_back();
    if (const Fluorescence* f = m.fluorescence())
      excitation_.back() = makeExcitationSampler(*f, scene_.lights(), kDefaultCmisEpsilon);
  }
}

const WavelengthDistribution* PathTracer::excitationSampler(const Material& material) const {
  const std::vector<Material>& all = scene_.materials();
  // A surface start's material (a sensor's receiver) need not be the scene's:
  // std::less orders pointers into different objects too.
  std::less<const Material*> before;
  if (!material.fluorescence() || before(&material, all.data()) || !before(&material, all.data() + all.size()))
    return nullptr;
  const std::optional<WavelengthDistribution>& g = excitation_[std::size_t(&material - all.data())];
  return g ? &*g : nullptr;
}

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

// A direction is usable only where the geometric and shading normals agree
// on the side; otherwise light would leak through the surface.
bool sameSide(const Vec3& wiWorld, const Vec3& ng, float wiLocalZ) {
  return (glm::dot(wiWorld, ng) > 0.0f) == (wiLocalZ > 0.0f);
}

// A vertex's random numbers, drawn together so that every path uses the
// same dimensions for the same purpose (stratification).
struct VertexNumbers {
  Vec2 lightPoint{0.0f}, bsdf{0.0f};
  double light = 0.0, lobe = 0.0, roulette = 0.0;
};

VertexNumbers drawVertex(PixelSampler& sampler) {
  VertexNumbers u;
  u.lightPoint = sampler.next2D();
  u.bsdf = sampler.next2D();
  Vec2 choices = sampler.next2D();  // x: which light, y: which BSDF lobe
  u.light = choices.x;
  u.lobe = choices.y;
  u.roulette = sampler.next1D();
  return u;
}

// What each branch of a split vertex draws for itself, from its own
// sub-sequence (PixelSampler::branch): its direction, lobe and roulette.
void drawContinuation(PixelSampler& sampler, VertexNumbers& u) {
  u.bsdf = sampler.next2D();
  Vec2 c = sampler.next2D();
  u.lobe = c.x;
  u.roulette = c.y;
}

// A first vertex with splitting on: the light sample's numbers are the
// sample's own, the continuation's branch 0's; `branchPair` is where the
// branches' dimensions start.
VertexNumbers drawSplitVertex(PixelSampler& sampler, std::uint32_t branches, std::uint32_t& branchPair) {
  VertexNumbers u;
  u.lightPoint = sampler.next2D();
  u.light = sampler.next2D().x;  // the pair's y is left unused: the lobe is a branch's choice
  branchPair = sampler.pairsUsed();
  sampler.branch(branchPair, 0, branches);
  drawContinuation(sampler, u);
  return u;
}

}  // namespace

// Path reuse splits the path at its secondary vertex y (DESIGN.md §4): when
// the observer takes y, contributions from there on go to the suffix
// instead of the pixel, and the suffix restarts the MIS bookkeeping with
// beta = pi = 1, because the prefix's pdf (cosine sampling at a diffuse x)
// is the same on every lane and reuse replaces its throughput by the
// balance heuristic over the neighbours' primary vertices.
LaneSpectrum PathTracer::trace(const PathStart& start, const WavelengthSample& lambda, PixelSampler& sampler,
                               PathScratch& scratch, PathStats& stats, PathObserver* observer) const {
  const LightSet& lights = scene_.lights();
  lights.evaluate(lambda, scratch.powers);
  const LanePowers& powers = scratch.powers;
  TupleReflectances& reflectances = scratch.reflectances;
  reflectances.newTuple();
  // The tuple the path carries: the camera's, until a fluorescent shift.
  const WavelengthSample* tuple = &lambda;
  WavelengthSample shiftedTuple;
  bool shifted = false;
  LaneMatrix toCamera;  // camera lane k's share of lane m's contributions, once shifted

  LaneSpectrum beta(1.0), pi(1.0), piBefore(0.0), radiance(0.0);
  LaneSpectrum* sink = &radiance;  // where contributions go: the pixel, or the reuse suffix
  std::vector<LaneSpectrum>& groups = scratch.groupRadiance;  // empty with one light group
  for (LaneSpectrum& g : groups) g = LaneSpectrum(0.0);
  // Every term goes to the sink, and a pixel's also to its light's group.
  double share = 1.0;  // a branch's weight, 1/k, once the path has split
  auto contribute = [&](std::size_t light, const LaneSpectrum& term) {
    LaneSpectrum camera = (shifted ? applied(toCamera, term) : term) * share;
    *sink += camera;
    if (!groups.empty() && sink == &radiance) groups[lights.groupOf(light)] += camera;
  };
  // The prefix's beta and pi, which a reuse suffix leaves out of its own.
  LaneSpectrum prefixBeta(1.0), prefixPi(1.0);
  bool lastDelta = true;  // the camera vertex: no light-sampling technique competes
  const SurfaceStart* surface = std::get_if<SurfaceStart>(&start);
  Vec3 origin(0.0f), direction(0.0f);  // a surface start traces its first ray from its own vertex
  if (surface) {
    direction = -surface->wo;
  } else {
    origin = std::get<CameraRay>(start).origin;
    direction = std::get<CameraRay>(start).direction;
  }
  ++stats.paths;

  // Continues the path from `here` along the sampled direction: the MIS
  // bookkeeping, roulette and the next ray. False when the path ends.
  auto advance = [&](const std::optional<BsdfSample>& bs, const Frame& frame, const Vec3& ng,
                     const SurfacePoint& here, double uRoulette, int depth) {
    if (!bs) return false;
    Vec3 wiWorld = frame.toWorld(bs->wi);
    if (!sameSide(wiWorld, ng, bs->wi.z)) return false;
    piBefore = pi;
    beta *= bs->f;
    pi *= bs->pdf;
    double scale = pi.max();
    if (!(scale > 0.0) || !std::isfinite(scale)) return false;
    beta *= 1.0 / scale;
    pi *= 1.0 / scale;
    piBefore *= 1.0 / scale;
    lastDelta = bs->delta;

    // Russian roulette on the largest per-lane estimator weight,
    // m·beta_j / Σ pi with m the lanes still alive: the throughput a
    // single-wavelength tracer would carry. A branch's share stays out of
    // it: each branch is rouletted as the unsplit path would be.
    if (depth + 1 >= settings_.russianRouletteDepth) {
      int alive = 0;
      for (int k = 0; k < kLanes; ++k) alive += pi[k] > 0.0;
      // Shifted, the camera lanes' throughput is toCamera · beta.
      double weight = shifted ? kLanes * (prefixBeta * applied(toCamera, beta)).max() / (prefixPi.max() * pi.sum())
                              : alive * (prefixBeta * beta).max() / (prefixPi * pi).sum();
      double survive = std::min(0.95, weight);
      if (!(uRoulette < survive)) return false;
      beta *= 1.0 / survive;
    }
    origin = offsetRayOrigin(here, wiWorld);
    direction = glm::normalize(wiWorld);
    return true;
  };

  // Splitting at the first vertex (PathSettings::firstVertexBranches): the
  // vertex, its emission and its light sample are shared; each of k
  // branches samples its own continuation and counts 1/k. The expectation
  // of the mean of k unbiased continuations is the continuation's, so the
  // estimator stays unbiased; the indirect light, which carries most of
  // the error, gets k samples for one camera ray and one light sample.
  // At the split vertex one light sample and k BSDF samples close the path
  // on a lamp, so the balance heuristic counts them as such (Veach 1997,
  // §9.2, with n_L = 1 and n_B = k): both denominators hold p_L + k p_B,
  // the light sample's at the vertex, each branch's, divided by its 1/k
  // share, where it hits the lamp.
  struct SplitVertex {
    const Material* material;
    int materialIndex;  // into the scene's materials (its reflectance at the tuple); −1 for a surface start
    ShadingPoint sp;
    Frame frame;
    Vec3 wo, ng;
    SurfacePoint here;
    LaneSpectrum beta, pi;
    std::uint32_t pair;  // the sampler's first branch dimension
  };
  std::optional<SplitVertex> split;
  const std::uint32_t branches = std::uint32_t(settings_.firstVertexBranches);

  for (std::uint32_t branch = 0; branch == 0 || (split && branch < branches); ++branch) {
    int firstDepth = 0;
    if (branch > 0) {
      const SplitVertex& v = *split;
      beta = v.beta;
      pi = v.pi;
      ShadingPoint sp = v.sp;
      if (shifted) {  // the last branch re-emitted: back to the camera's tuple
        shifted = false;
        tuple = &lambda;
        lights.evaluate(lambda, scratch.powers);
        reflectances.newTuple();
        const SpectrumTable* t = v.materialIndex >= 0 ? v.material->reflectanceTable() : nullptr;
        sp.tableReflectance = t ? reflectances.at(std::size_t(v.materialIndex), *t, *tuple) : nullptr;
      }
      sampler.branch(v.pair, branch, branches);
      VertexNumbers u;
      drawContinuation(sampler, u);
      VertexScattering scattering = v.material->scatter(sp, v.wo, nullptr, u.bsdf, u.lobe, *tuple);
      if (!advance(scattering.sampled, v.frame, v.ng, v.here, u.roulette, 0)) continue;
      firstDepth = 1;
    }
    for (int depth = firstDepth;; ++depth) {
      std::optional<SurfaceHit> hit;
      if (depth == 0 && surface) {
        hit = surface->hit;
      } else {
        ++stats.rays;
        hit = scene_.intersect(origin, direction);
      }
      if (!hit) break;

      // Emission reached by the camera ray or a BSDF sample.
      // Light sampling covers it unless the last bounce was a delta; without
      // light sampling (Technique::kBsdf) BSDF sampling stands alone, and
      // without BSDF sampling (kNee) only what light sampling cannot reach.
      const bool lightSamplingCovers = !lastDelta && settings_.technique != Technique::kBsdf;
      if (hit->light >= 0 && (lastDelta || settings_.technique != Technique::kNee)) {
        float cosLight = -glm::dot(hit->geometricNormal, direction);
        LaneSpectrum le = lights.emittedRadiance(hit->light, cosLight, direction, powers);
        if (!le.isZero()) {
          LaneSpectrum denominator = pi;
          // Right after a split, the light sample competes with k BSDF
          // samples (the branches), each counting 1/k (below, "Splitting").
          if (lightSamplingCovers)
            denominator += piBefore * lights.pdfOfHit(hit->light, hit->distance, cosLight, powers) *
                           (depth == 1 && split ? 1.0 / branches : 1.0);
          double sum = denominator.sum();
          if (sum > 0.0) contribute(std::size_t(hit->light), beta * le * (1.0 / sum));
        }
      }
      const Material* scatters = depth == 0 && surface ? surface->material
                                 : hit->material >= 0  ? &scene_.materials()[hit->material]
                                                       : nullptr;
      if (depth >= settings_.maxDepth || !scatters) break;

      const Material& material = *scatters;
      // The first vertex splits unless path reuse takes the path apart there,
      // the vertex re-emits (its tuple would change per branch) or it is
      // purely specular (one continuation is all there is).
      const bool splitLayout = depth == 0 && branches > 1 && !observer;
      const bool splits = splitLayout && !material.fluorescence() && material.hasNonDeltaLobe();

      // This bounce's random numbers: not drawn before the path is known to
      // scatter here, since a path that escapes needs none.
      // With splitting on, every first vertex draws its continuation's as
      // branch 0 (sampler.h), whether it splits or not: an unsplit sample i
      // then goes on as sample i·k, and never repeats another's branch.
      std::uint32_t branchPair = 0;
      const VertexNumbers u = splitLayout ? drawSplitVertex(sampler, branches, branchPair) : drawVertex(sampler);

      Frame frame = Frame::fromNormal(hit->shadingNormal);
      Vec3 wo = frame.toLocal(-direction);
      if (observer && shifted) {
        // Path reuse shares tuples between pixels: a shifted path is not offered.
      } else if (observer && depth == 0) {
        observer->primary(*hit, material, -direction);
      } else if (observer && depth == 1) {
        if (LaneSpectrum* suffix = observer->secondary(*hit, material)) {
          // Roulette keeps deciding on the whole path's throughput, as it
          // would without reuse (any survival probability is unbiased; this
          // one keeps the path lengths, and so the cost, of the path tracer).
          prefixBeta = beta;
          prefixPi = pi;
          beta = pi = LaneSpectrum(1.0);
          piBefore = LaneSpectrum(0.0);
          sink = suffix;
          *sink = LaneSpectrum(0.0);
        }
      }
      ShadingPoint sp{hit->uv};
      // A surface start's material is not the scene's (no index to keep its reflectance under).
      const int materialIndex = depth == 0 && surface ? -1 : hit->material;
      if (const SpectrumTable* t = materialIndex >= 0 ? material.reflectanceTable() : nullptr)
        sp.tableReflectance = reflectances.at(std::size_t(materialIndex), *t, *tuple);
      const Vec3& ng = hit->geometricNormal;
      const SurfacePoint here = hit->point();

      // Fluorescence: the elastic term, or the shift (above). The pair of
      // random numbers is drawn at every fluorescent vertex, whichever term.
      bool reemits = false;
      if (material.fluorescence()) {
        Vec2 uTerm = sampler.next2D();  // x: which term, y: the excitation tuple
        if (const WavelengthDistribution* g = excitationSampler(material)) {
          double elastic = material.elasticProbability(sp, *tuple);
          if (uTerm.x < elastic) {
            beta *= 1.0 / elastic;
          } else {
            double sum = pi.sum();
            if (!(sum > 0.0)) break;
            WavelengthSample next = g->sampleTuple(uTerm.y);
            double closing = 1.0 / ((1.0 - elastic) * sum);
            LaneMatrix step;
            material.fluorescence()->atLanes(next, *tuple, step);  // κ(ν_n → λ_m)
            for (int m = 0; m < kLanes; ++m)
              for (int n = 0; n < kLanes; ++n) step[m][n] *= beta[m] * closing / next.pdf[n];
            toCamera = shifted ? product(toCamera, step) : step;
            shifted = true;
            shiftedTuple = next;
            tuple = &shiftedTuple;
            lights.evaluate(*tuple, scratch.powers);
            reflectances.newTuple();
            sp.tableReflectance = nullptr;  // it was the old tuple's
            beta = pi = LaneSpectrum(1.0);
            piBefore = LaneSpectrum(0.0);
            reemits = true;
          }
        }
      }

      // The mainstream alternative to MIS across lanes at dispersion: from the
      // first dispersive vertex on, the hero carries on alone. Done before
      // next-event estimation so that both techniques at this vertex, and all
      // later ones, are weighted over the hero only (their weights still sum
      // to one).
      if (settings_.dispersion == DispersionMode::kTerminateSecondary && material.isDispersive()) {
        for (int k = 1; k < kLanes; ++k) beta[k] = pi[k] = piBefore[k] = 0.0;
      }

      // Next-event estimation: a light sample, and the BSDF toward it
      // evaluated in the same call that samples the BSDF (Material::scatter).
      std::optional<LightSample> ls;
      Vec3 wi(0.0f);
      if (material.hasNonDeltaLobe()) {
        ls = lights.sample(hit->position, u.light, u.lightPoint, powers);
        if (ls) wi = frame.toLocal(ls->wi);
        if (ls && !sameSide(ls->wi, ng, wi.z)) ls.reset();
        if (ls && !ls->delta && settings_.technique == Technique::kBsdf) ls.reset();
      }
      VertexScattering scattering = reemits ? material.scatterReemission(wo, ls ? &wi : nullptr, u.bsdf)
                                            : material.scatter(sp, wo, ls ? &wi : nullptr, u.bsdf, u.lobe, *tuple);
      if (ls && !scattering.fLight.isZero()) {
        ++stats.rays;
        if (scene_.visible(here, ls->target)) {
          LaneSpectrum pTechniques = ls->selection * ls->pdfSolidAngle;
          if (!ls->delta && settings_.technique == Technique::kMis)
            pTechniques += material.pdf(sp, wo, wi, *tuple) * (splits ? double(branches) : 1.0);
          double sum = (pi * pTechniques).sum();
          if (sum > 0.0) contribute(ls->light, beta * scattering.fLight * ls->emitted * (1.0 / sum));
        }
      }

      // Continue by BSDF sampling at the hero.
      if (splits) {
        split = SplitVertex{&material, materialIndex, sp, frame, wo, ng, here, beta, pi, branchPair};
        share = 1.0 / branches;
      }
      if (!advance(scattering.sampled, frame, ng, here, u.roulette, depth)) break;
    }
  }

  if (sink != &radiance && !sink->isFinite()) {
    ++stats.nonFinite;
    *sink = LaneSpectrum(0.0);
  }
  if (!radiance.isFinite()) {
    ++stats.nonFinite;
    for (LaneSpectrum& g : groups) g = LaneSpectrum(0.0);
    return LaneSpectrum(0.0);
  }
  return radiance;
}

}  // namespace phosphor
