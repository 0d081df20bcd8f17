#include "path_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <variant>

#include "core/render/frame.h"
#include "integrators/path/path_walk.h"
#include "integrators/path/roulette_boost.h"
#include "integrators/wavelength_samplers.h"

namespace phosphor {

// The path's state and the MIS arithmetic are PathWalk's (path_walk.h);
// trace() below decides what happens at each vertex.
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
  PathWalk walk(lambda, lights, scratch);
  const SurfaceStart* surface = std::get_if<SurfaceStart>(&start);
  if (surface) {
    walk.startAlong(Vec3(0.0f), -surface->wo);  // the first vertex is the start's own: no ray
  } else {
    walk.startAlong(std::get<CameraRay>(start).origin, std::get<CameraRay>(start).direction);
  }
  ++stats.paths;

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
  LightSample& lightSample = scratch.lightSample;
  const auto branches = std::uint32_t(branchesFor(scratch.pixelDarkness, settings_.firstVertexBranches));
  const RouletteRule roulette{settings_.russianRouletteDepth, settings_.rouletteWeight};

  for (std::uint32_t branch = 0; branch == 0 || (split && branch < branches); ++branch) {
    int firstDepth = 0;
    if (branch > 0) {
      const SplitVertex& v = *split;
      ShadingPoint sp = v.sp;
      // The last branch re-emitted: back in the camera's tuple, its reflectance too.
      if (walk.restart(v.beta, v.pi)) sp.tableReflectance = walk.reflectance(*v.material, v.materialIndex);
      sampler.branch(v.pair, branch, branches);
      VertexNumbers u;
      drawContinuation(sampler, u);
      VertexScattering scattering = v.material->scatter(sp, v.wo, nullptr, u.bsdf, u.lobe, walk.tuple());
      if (!walk.advance(scattering.sampled, v.frame, v.ng, v.here, u.roulette, 0, roulette)) continue;
      firstDepth = 1;
    }
    for (int depth = firstDepth;; ++depth) {
      const bool atStart = depth == 0 && surface;  // the surface start's own vertex: no ray
      if (!atStart) ++stats.rays;
      const std::optional<SurfaceHit> hit =
          atStart ? std::optional<SurfaceHit>(surface->hit) : scene_.intersect(walk.origin(), walk.direction());
      if (!hit) break;

      // Emission reached by the camera ray or a BSDF sample.
      // Light sampling covers it unless the last bounce was a delta; without
      // light sampling (Technique::kBsdf) BSDF sampling stands alone, and
      // without BSDF sampling (kNee) only what light sampling cannot reach.
      // Right after a split, the light sample competes with k BSDF samples
      // (the branches), each counting 1/k (above, "Splitting").
      if (hit->light >= 0 && (walk.lastDelta() || settings_.technique != Technique::kNee))
        walk.addEmission(*hit, !walk.lastDelta() && settings_.technique != Technique::kBsdf,
                         depth == 1 && split ? 1.0 / branches : 1.0);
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
      Vec3 wo = frame.toLocal(-walk.direction());
      if (observer && walk.shifted()) {
        // Path reuse shares tuples between pixels: a shifted path is not offered.
      } else if (observer && depth == 0) {
        observer->primary(*hit, material, -walk.direction());
      } else if (observer && depth == 1) {
        // Roulette keeps deciding on the whole path's throughput, as it
        // would without reuse (any survival probability is unbiased; this
        // one keeps the path lengths, and so the cost, of the path tracer).
        if (LaneSpectrum* suffix = observer->secondary(*hit, material)) walk.takeSuffix(suffix);
      }
      ShadingPoint sp{hit->uv};
      // A surface start's material is not the scene's (no index to keep its reflectance under).
      const int materialIndex = depth == 0 && surface ? -1 : hit->material;
      sp.tableReflectance = walk.reflectance(material, materialIndex);
      const Vec3& ng = hit->geometricNormal;
      const SurfacePoint here = hit->point();

      // Fluorescence: the elastic term, or the shift (path_walk.h). The pair
      // of random numbers is drawn at every fluorescent vertex, whichever term.
      bool reemits = false;
      if (material.fluorescence()) {
        Vec2 uTerm = sampler.next2D();  // x: which term, y: the excitation tuple
        if (const WavelengthDistribution* g = excitationSampler(material)) {
          double elastic = material.elasticProbability(sp, walk.tuple());
          if (uTerm.x < elastic) {
            walk.scaleBeta(1.0 / elastic);
          } else {
            if (!walk.shift(g->sampleTuple(uTerm.y), *material.fluorescence(), elastic)) break;
            sp.tableReflectance = nullptr;  // it was the old tuple's
            reemits = true;
          }
        }
      }

      // The mainstream alternative to MIS across lanes at dispersion: from the
      // first dispersive vertex on, the hero carries on alone. Done before
      // next-event estimation so that both techniques at this vertex, and all
      // later ones, are weighted over the hero only (their weights still sum
      // to one).
      if (settings_.dispersion == DispersionMode::kTerminateSecondary && material.isDispersive()) walk.keepHeroOnly();

      // Next-event estimation: a light sample, and the BSDF toward it
      // evaluated in the same call that samples the BSDF (Material::scatter).
      const LightSample* ls = nullptr;
      Vec3 wi(0.0f);
      if (material.hasNonDeltaLobe() &&
          lights.sample(hit->position, u.light, u.lightPoint, walk.powers(), lightSample)) {
        ls = &lightSample;
        wi = frame.toLocal(ls->wi);
        if (!sameSide(ls->wi, ng, wi.z)) ls = nullptr;
        if (ls && !ls->delta && settings_.technique == Technique::kBsdf) ls = nullptr;
      }
      VertexScattering scattering =
          reemits ? material.scatterReemission(wo, ls ? &wi : nullptr, u.bsdf)
                  : material.scatter(sp, wo, ls ? &wi : nullptr, u.bsdf, u.lobe, walk.tuple());
      if (ls && !scattering.fLight.isZero()) {
        ++stats.rays;
        if (scene_.visible(here, ls->target)) {
          std::optional<LaneSpectrum> bsdfPdf;  // BSDF sampling competes: k samples at a split vertex
          if (!ls->delta && settings_.technique == Technique::kMis)
            bsdfPdf = material.pdf(sp, wo, wi, walk.tuple()) * (splits ? double(branches) : 1.0);
          walk.addLightSample(*ls, scattering.fLight, bsdfPdf);
        }
      }

      // Continue by BSDF sampling at the hero.
      if (splits) {
        split = SplitVertex{&material, materialIndex, sp, frame, wo, ng, here, walk.beta(), walk.pi(), branchPair};
        walk.setShare(1.0 / branches);
      }
      if (!walk.advance(scattering.sampled, frame, ng, here, u.roulette, depth, roulette)) break;
    }
  }
  return walk.finish(stats);
}

}  // namespace phosphor
