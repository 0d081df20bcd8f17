#include "lights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "spectral/spectrum_table_lanes.h"

namespace phosphor {

float SpotLight::falloff(float cosTheta) const {
  if (cosTheta >= cosFalloffStart) return 1.0f;
  if (cosTheta <= cosCone) return 0.0f;
  float t = (cosTheta - cosCone) / (cosFalloffStart - cosCone);
  return t * t * (3.0f - 2.0f * t);
}

double powerFactor(const Light& light) {
  constexpr double pi = 3.14159265358979323846;
  return std::visit(
      [&](const auto& l) -> double {
        using L = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<L, AreaLight>) {
          // A Lambertian emitter of radiance L over area A emits π A L per
          // face; a luminous opening emits its table's front half.
          if (l.table) return l.frontFlux;
          return (l.twoSided ? 2.0 : 1.0) * pi * l.area;
        } else if constexpr (std::is_same_v<L, PointLight>) {
          return 4.0 * pi;
        } else if constexpr (std::is_same_v<L, LuminaireLight>) {
          return l.tableFlux;  // Φ(λ) = intensity(λ) ∫ candela dω
        } else {
          // ∫ falloff dω = 2π ∫ f(cos θ) d cos θ; the smoothstep over
          // [cosCone, cosStart] integrates to half that interval.
          double inner = 1.0 - l.cosFalloffStart, ramp = l.cosFalloffStart - l.cosCone;
          return 2.0 * pi * (inner + 0.5 * ramp);
        }
      },
      light);
}

LightSet::LightSet(std::vector<Light> lights, const std::vector<TriangleMesh>& meshes,
                   std::vector<std::uint32_t> groups)
    : lights_(std::move(lights)), meshLight_(meshes.size(), -1), meshes_(&meshes), group_(std::move(groups)) {
  if (!group_.empty() && group_.size() != lights_.size())
    throw std::logic_error("LightSet: one group per light");
  for (std::uint32_t g : group_) groupCount_ = std::max<std::size_t>(groupCount_, std::size_t(g) + 1);
  for (std::size_t i = 0; i < lights_.size(); ++i) {
    if (auto* a = std::get_if<AreaLight>(&lights_[i])) {
      const TriangleMesh& m = meshes[a->mesh];
      a->triangleCdf.resize(m.triangleCount());
      a->triangleFrame = triangleFrames(m);
      double sum = 0.0;
      for (std::size_t t = 0; t < m.triangleCount(); ++t) {
        sum += m.triangleArea(t);
        a->triangleCdf[t] = static_cast<float>(sum);
      }
      for (float& c : a->triangleCdf) c = static_cast<float>(c / sum);
      a->triangleCdf.back() = 1.0f;
      a->area = static_cast<float>(sum);
      meshLight_[a->mesh] = static_cast<int>(i);
    }
    factor_.push_back(powerFactor(lights_[i]));
  }
  byReach_ = lights_.size() >= 2 && lights_.size() <= kLightsSelectedByReach;
  reach_.resize(lights_.size());
  for (std::size_t i = 0; i < lights_.size(); ++i) {
    Reach& r = reach_[i];
    const auto* a = std::get_if<AreaLight>(&lights_[i]);
    if (!a) {
      const auto* spot = std::get_if<SpotLight>(&lights_[i]);
      const auto* luminaire = std::get_if<LuminaireLight>(&lights_[i]);
      r.centre = spot ? spot->position : luminaire ? luminaire->position : std::get<PointLight>(lights_[i]).position;
      r.scale = factor_[i] > 0.0 && std::isfinite(1.0 / factor_[i]) ? 1.0 / factor_[i] : 0.0;
      r.kind = spot ? Reach::kSpot : luminaire ? Reach::kLuminaire : Reach::kPlain;
      if (luminaire) r.bands = candelaBoundByHeight(*luminaire->table);
      directional_ = directional_ || r.kind != Reach::kPlain;
      continue;
    }
    const TriangleMesh& m = meshes[a->mesh];
    Vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (std::uint32_t v : m.indices) lo = glm::min(lo, m.positions[v]), hi = glm::max(hi, m.positions[v]);
    r.centre = 0.5f * (lo + hi);
    r.radius2 = std::max(0.25f * glm::dot(hi - lo, hi - lo), std::numeric_limits<float>::min());
    r.radius = std::sqrt(r.radius2);
    r.scale = 1.0 / (3.14159265358979323846 * (a->twoSided && !a->table ? 2.0 : 1.0));
    if (a->twoSided || a->triangleFrame.empty()) continue;
    // One-sided and planar (every triangle's normal within about 0.3° of
    // the first's): a point clearly behind the plane sees only back faces.
    // "Clearly" allows for the triangles' tilt: a triangle whose normal
    // differs from n by t puts its own plane up to t·(d + ρ) above n's at
    // distance d.
    const Vec3 n = a->triangleFrame[0].normal;
    bool planar = true;
    float slack = 0.0f;
    for (const TriangleFrame& f : a->triangleFrame) {
      planar = planar && glm::dot(f.normal, n) > 0.99999f;
      slack = std::max(slack, f.error);
      r.planeTilt = std::max(r.planeTilt, glm::length(f.normal - n));
    }
    const float offset = glm::dot(n, r.centre);
    for (std::uint32_t v : m.indices) slack = std::max(slack, std::abs(glm::dot(n, m.positions[v]) - offset));
    if (!planar) continue;
    r.planeNormal = n;
    r.planeSlack = 2.0f * slack + 1e-6f * r.radius;
    r.cosine = true;
  }
}

int LightSet::heightBand(float z) {
  return std::clamp(int((z + 1.0f) * (0.5f * kLuminaireBands)), 0, kLuminaireBands - 1);
}

// The table's largest candela over each band of local z (the height of a
// unit direction in the luminaire's frame): the largest corner of every
// grid cell that reaches into the band, since the bilinear interpolant
// never exceeds its cell's corners. z depends on the vertical angle alone
// for types C and A; a type B cell may span any height. Each cell's range
// is widened by 1e-3 for the float rounding of the query's z.
std::array<float, LightSet::kLuminaireBands> LightSet::candelaBoundByHeight(const PhotometricTable& t) {
  std::array<float, kLuminaireBands> bands{};
  const std::size_t nh = t.horizontalDeg.size(), nv = t.verticalDeg.size();
  for (std::size_t ih = 0; ih < std::max<std::size_t>(nh, 2) - 1; ++ih)
    for (std::size_t iv = 0; iv < std::max<std::size_t>(nv, 2) - 1; ++iv) {
      const std::size_t h1 = std::min(ih + 1, nh - 1), v1 = std::min(iv + 1, nv - 1);
      const double top = std::max({t.at(ih, iv), t.at(ih, v1), t.at(h1, iv), t.at(h1, v1)});
      double zLow = -1.0, zHigh = 1.0;
      if (t.type != PhotometricType::B) {
        const double z0 = t.direction(t.horizontalDeg[ih], t.verticalDeg[iv]).z;
        const double z1 = t.direction(t.horizontalDeg[ih], t.verticalDeg[v1]).z;
        zLow = std::min(z0, z1) - 1e-3, zHigh = std::max(z0, z1) + 1e-3;
      }
      for (int b = heightBand(float(zLow)); b <= heightBand(float(zHigh)); ++b)
        bands[b] = std::max(bands[b], float(top));
    }
  return bands;
}

namespace {
const SpectrumTable& tableOf(const Light& light) {
  return std::visit(
      [](const auto& l) -> const SpectrumTable& {
        using L = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<L, AreaLight>) return l.radiance;
        else return l.intensity;
      },
      light);
}
}  // namespace

const SpectrumTable& LightSet::emissionTable(std::size_t l) const { return tableOf(lights_[l]); }

double LightSet::power(std::size_t l, double lambda) const {
  return factor_[l] * tableOf(lights_[l]).eval(lambda);
}

LanePowers LightSet::makeScratch() const {
  LanePowers p;
  p.emission.resize(lights_.size());
  p.perLight.resize(lights_.size());
  p.heroCdf.resize(lights_.size());
  return p;
}

void LightSet::evaluate(const WavelengthSample& lambda, LanePowers& out) const {
  out.total = LaneSpectrum(0.0);
  double cdf = 0.0;
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const SpectrumTable& t = tableOf(lights_[l]);
    evalLanes(t, lambda.lambda, out.emission[l].v);
    out.perLight[l] = factor_[l] * out.emission[l];
    out.total += out.perLight[l];
    cdf += out.perLight[l][0];
    out.heroCdf[l] = cdf;
  }
}

std::optional<LightSample> LightSet::sample(const Vec3& p, double uLight, const Vec2& uPoint,
                                            const LanePowers& powers) const {
  LightSample s;
  if (!sample(p, uLight, uPoint, powers, s)) return std::nullopt;
  return s;
}

bool LightSet::sample(const Vec3& p, double uLight, const Vec2& uPoint, const LanePowers& powers,
                      LightSample& s) const {
  if (lights_.empty() || !(powers.total[0] > 0.0)) return false;
  std::size_t l = 0;
  if (byReach_) {
    std::array<double, kLightsSelectedByReach> reach;
    reachAt(p, reach.data());
    const LaneSpectrum total = reachWeightedTotal(reach.data(), powers);
    if (!(total[0] > 0.0)) return false;
    double target = uLight * total[0], cdf = 0.0;
    l = lights_.size();
    for (std::size_t m = 0; m < lights_.size(); ++m) {
      double w = powers.perLight[m][0] * reach[m];
      if (!(w > 0.0)) continue;
      l = m;  // the last light with weight, should u reach the very top
      cdf += w;
      if (target < cdf) break;
    }
    s.selection = safeDivide(reach[l] * powers.perLight[l], total);
  } else {
    double target = uLight * powers.heroCdf.back();
    auto it = std::upper_bound(powers.heroCdf.begin(), powers.heroCdf.end(), target);
    l = std::min<std::size_t>(it - powers.heroCdf.begin(), lights_.size() - 1);
    while (l > 0 && powers.perLight[l][0] <= 0.0) --l;  // u at the very top
    s.selection = safeDivide(powers.perLight[l], powers.total);
  }

  s.light = static_cast<std::uint32_t>(l);
  const Light& light = lights_[l];
  if (const auto* a = std::get_if<AreaLight>(&light)) {
    const TriangleMesh& m = (*meshes_)[a->mesh];
    // Triangle by area, then a uniform point on it; the area pdf is 1/A.
    float u0 = uPoint.x;
    auto t = static_cast<std::size_t>(
        std::lower_bound(a->triangleCdf.begin(), a->triangleCdf.end(), u0) - a->triangleCdf.begin());
    t = std::min(t, a->triangleCdf.size() - 1);
    float lo = t == 0 ? 0.0f : a->triangleCdf[t - 1];
    float remapped = std::clamp((u0 - lo) / std::max(a->triangleCdf[t] - lo, 1e-30f), 0.0f, 0.99999994f);
    float su = std::sqrt(remapped), b1 = 1.0f - su, b2 = uPoint.y * su;
    const Vec3 &v0 = m.positions[m.indices[3 * t]], &v1 = m.positions[m.indices[3 * t + 1]],
               &v2 = m.positions[m.indices[3 * t + 2]];
    Vec3 q = b1 * v0 + b2 * v1 + (1.0f - b1 - b2) * v2;
    const Vec3& n = a->triangleFrame[t].normal;
    Vec3 d = q - p;
    float dist2 = glm::dot(d, d);
    if (!(dist2 > 0.0f)) return false;
    s.distance = std::sqrt(dist2);
    s.wi = d / s.distance;
    float cosLight = -glm::dot(n, s.wi);
    if (cosLight <= 0.0f && !a->twoSided) return false;
    float c = std::abs(cosLight);
    if (c < 1e-7f) return false;
    s.delta = false;
    s.pdfSolidAngle = double(dist2) / (double(a->area) * c);
    s.emitted = powers.emission[l];
    if (a->table) s.emitted = a->photometricFactor(-s.wi, c) * s.emitted;
    s.target = {q, n, a->triangleFrame[t].error, {a->mesh, static_cast<std::uint32_t>(t)}};
    return true;
  }
  // Point, spot and luminaire lights: a delta in position.
  const auto* spot = std::get_if<SpotLight>(&light);
  const auto* luminaire = std::get_if<LuminaireLight>(&light);
  const Vec3 position = spot ? spot->position : luminaire ? luminaire->position : std::get<PointLight>(light).position;
  Vec3 d = position - p;
  float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return false;
  s.distance = std::sqrt(dist2);
  s.wi = d / s.distance;
  s.delta = true;
  s.pdfSolidAngle = 1.0;
  float scale = 1.0f / dist2;
  if (spot) scale *= spot->falloff(-glm::dot(spot->frame.n, s.wi));
  if (luminaire) scale *= static_cast<float>(luminaire->candelaToward(-s.wi));
  if (!(scale > 0.0f)) return false;
  s.emitted = double(scale) * powers.emission[l];
  s.target = {position, Vec3(0.0f), coordinateError(position), {}};
  return true;
}

LaneSpectrum LightSet::pdfOfHit(int l, const Vec3& from, float distance, float cosAtLight,
                                const LanePowers& powers) const {
  const auto& a = std::get<AreaLight>(lights_[l]);
  float c = std::abs(cosAtLight);
  if (c < 1e-7f || (cosAtLight <= 0.0f && !a.twoSided)) return LaneSpectrum(0.0);
  double pdf = double(distance) * distance / (double(a.area) * c);
  return selection(std::size_t(l), from, powers) * pdf;
}

LaneSpectrum LightSet::selection(std::size_t l, const Vec3& p, const LanePowers& powers) const {
  if (!byReach_) return safeDivide(powers.perLight[l], powers.total);
  std::array<double, kLightsSelectedByReach> reach;
  reachAt(p, reach.data());
  return selectionGiven(l, reach.data(), powers);
}

LaneSpectrum LightSet::reachWeightedTotal(const double* reach, const LanePowers& powers) const {
  LaneSpectrum total(0.0);
  for (std::size_t m = 0; m < lights_.size(); ++m) total += reach[m] * powers.perLight[m];
  return total;
}

LaneSpectrum LightSet::selectionGiven(std::size_t l, const double* reach, const LanePowers& powers) const {
  return safeDivide(reach[l] * powers.perLight[l], reachWeightedTotal(reach, powers));
}

void LightSet::reachAt(const Vec3& p, double* reach) const {
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const Reach& r = reach_[l];
    const Vec3 d = r.centre - p;
    const float dist2 = glm::dot(d, d), denominator = std::max(dist2, r.radius2);
    double value = denominator > 0.0f ? r.scale / double(denominator) : 0.0;  // zero for a point light at p itself
    if (r.cosine) {
      // In front of a one-sided plane, the emitter's cosine toward p, h / d
      // with h the height over the plane, no smaller than ρ / d (whose part
      // of the emitter is nearer); clearly behind it, nothing.
      const float height = -glm::dot(r.planeNormal, d), dist = std::sqrt(dist2);
      if (height < -(r.planeSlack + r.planeTilt * (dist + r.radius))) value = 0.0;
      else value *= std::max(height, r.radius) / std::max(dist, r.radius);
    }
    reach[l] = value;
  }
  if (!directional_) return;
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const Reach& r = reach_[l];
    if (r.kind == Reach::kPlain) continue;
    // A spot's falloff toward p, computed as LightSet::sample computes it,
    // so that a spot it would reject (p outside the cone) has no weight; a
    // luminaire's bound on its candela at p's height in its frame.
    const Vec3 d = r.centre - p;
    const float dist2 = glm::dot(d, d);
    if (!(dist2 > 0.0f)) continue;
    const Vec3 wi = d / std::sqrt(dist2);
    if (r.kind == Reach::kSpot) {
      const auto& spot = std::get<SpotLight>(lights_[l]);
      reach[l] *= double(spot.falloff(-glm::dot(spot.frame.n, wi)));
    } else {
      const float z = -glm::dot(std::get<LuminaireLight>(lights_[l]).frame.n, wi);
      reach[l] *= double(r.bands[heightBand(z)]);
    }
  }
}

LaneSpectrum LightSet::emittedRadiance(int l, float cosAtLight, const Vec3& direction,
                                       const LanePowers& powers) const {
  const auto& a = std::get<AreaLight>(lights_[l]);
  if (cosAtLight <= 0.0f && !a.twoSided) return LaneSpectrum(0.0);
  if (a.table) return a.photometricFactor(-direction, cosAtLight) * powers.emission[l];
  return powers.emission[l];
}

}  // namespace phosphor
