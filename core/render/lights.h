#pragma once
// The scene's emitters: area lights (an emitting mesh), point lights and
// spot lights, each with its exact spectral power Φ_l(λ) in W/nm.
//
// Light selection follows DESIGN.md §3: a light is chosen at the hero
// wavelength, and the selection probability of the same light at every
// other lane enters the MIS denominator. With one light, or more than
// kLightsSelectedByReach, the probability is Φ_l(λ_0) / Σ_m Φ_m(λ_0). With
// two to kLightsSelectedByReach lights it is Φ_l(λ_0) r_l(p) / Σ_m Φ_m(λ_0)
// r_m(p), with r_l the light's reach at the shading point p (reachAt): an
// estimate of the irradiance it could give there. A delta light's reach is
// zero only where its light sample would be rejected (outside a spot's cone,
// a luminaire's dark bands, p at the light itself); an area light's is zero
// behind its plane if it is one-sided and planar, where BSDF sampling alone
// finds whatever it emits (MIS gives that technique all the weight there).
// Positive weights elsewhere keep the estimator unbiased; these spend fewer
// shadow rays on lamps that are far away or facing away (docs/performance.md,
// "Light selection by reach"). Emission tables at the lane wavelengths, and
// the powers made from them, are evaluated once per camera path
// (LanePowers), not per vertex.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "core/render/frame.h"
#include "core/render/shared/lane_spectrum.h"
#include "core/render/surface_point.h"
#include "core/render/triangle_mesh.h"
#include "spectral/photometry/photometric_table.h"
#include "spectral/spectrum_table.h"

namespace phosphor {

struct AreaLight {
  std::uint32_t mesh = 0;
  SpectrumTable radiance;  // W·m⁻²·sr⁻¹·nm⁻¹, already scaled
  bool twoSided = false;
  float area = 0.0f;
  std::vector<float> triangleCdf;  // cumulative area fraction per triangle, last = 1
  std::vector<TriangleFrame> triangleFrame;  // per triangle (triangle_mesh.h)
  // A measured luminaire's luminous opening (a planar shape), the near-
  // field model: the radiance toward ω leaving the front face is
  // radiance(λ) · candela(ω) / (area · cos θ), so that the whole opening
  // has the file's intensity in every direction of the front half. Then
  // `radiance` is per candela, and `frame` is the luminaire's (n = −nadir,
  // the back of the opening). Null for a Lambertian emitter.
  std::shared_ptr<const PhotometricTable> table;
  Frame frame{};  // zero for a Lambertian emitter, which has no photometric frame
  double frontFlux = 0.0;  // ∫ candela dω over the front half, lm
  // The factor on `radiance` toward a world direction leaving the front
  // face with cos θ = cosFront > 0.
  double photometricFactor(const Vec3& direction, float cosFront) const {
    Vec3 d = frame.toLocal(direction);
    return table->intensity({d.x, d.y, d.z}) / (double(area) * cosFront);
  }
};

struct PointLight {
  Vec3 position{0.0f};
  SpectrumTable intensity;  // W·sr⁻¹·nm⁻¹
};

struct SpotLight {
  Vec3 position{0.0f};
  Frame frame;  // n = beam axis
  float cosCone = 0.0f, cosFalloffStart = 0.0f;
  SpectrumTable intensity;  // on the axis, W·sr⁻¹·nm⁻¹
  // I(θ)/I(0): 1 inside the falloff start, smoothstep in cos θ to 0 at the cone.
  float falloff(float cosTheta) const;
};

// A measured luminaire (IES LM-63, EULUMDAT) as a point at its photometric
// centre: I(λ, ω) = intensity(λ) · candela(ω), the file's table read in the
// luminaire's frame. That is the far-field model; it holds where receivers
// are at least five times the luminous opening's largest dimension away.
struct LuminaireLight {
  Vec3 position{0.0f};
  // The luminaire's axes in the world: s = C0 (local +x), t = local +y,
  // n = local +z, up (the nadir is −n).
  Frame frame;
  SpectrumTable intensity;  // W·sr⁻¹·nm⁻¹ per candela of the table
  std::shared_ptr<const PhotometricTable> table;
  double tableFlux = 0.0;  // ∫ candela dω over the sphere, lm
  // The table's candela toward a world direction leaving the luminaire.
  double candelaToward(const Vec3& direction) const {
    Vec3 d = frame.toLocal(direction);
    return table->intensity({d.x, d.y, d.z});
  }
};

using Light = std::variant<AreaLight, PointLight, SpotLight, LuminaireLight>;

// Φ_l(λ) / table(λ): the constant that turns a light's table into its power.
double powerFactor(const Light& light);

// Per-path scratch, sized once per thread: Φ_l at the lane wavelengths.
struct LanePowers {
  std::vector<LaneSpectrum> emission;  // light l's table (radiance or intensity) per lane
  std::vector<LaneSpectrum> perLight;  // Φ_l = powerFactorOf(l) · emission[l]
  LaneSpectrum total;
  std::vector<double> heroCdf;  // cumulative Φ_l(λ_0), unnormalised
};

struct LightSample {
  Vec3 wi{0.0f};          // unit, from the shading point toward the light
  float distance = 0.0f;  // to the sampled point
  LaneSpectrum emitted;   // radiance (area) or intensity / d² (point, spot) per lane
  double pdfSolidAngle = 0.0;  // of the position sample given the light; 1 for delta lights
  bool delta = false;          // point, spot and luminaire lights: not reachable by BSDF sampling
  LaneSpectrum selection;      // P(light | λ_k) for every lane k
  SurfacePoint target;         // the sampled point, for the shadow ray (Scene::visible)
  std::uint32_t light = 0;     // which light was chosen (its group: LightSet::groupOf)
};

class LightSet {
 public:
  LightSet() = default;
  // groups: each light's light group (an index into Scene::lightGroups()),
  // parallel to lights; empty puts every light in group 0.
  LightSet(std::vector<Light> lights, const std::vector<TriangleMesh>& meshes, std::vector<std::uint32_t> groups = {});

  std::size_t size() const { return lights_.size(); }
  const Light& light(std::size_t i) const { return lights_[i]; }
  // At most this many lights are selected by their reach at the shading
  // point (above); a scene with more selects by power alone, since the
  // reach costs a distance per light per vertex.
  static constexpr std::size_t kLightsSelectedByReach = 8;
  // A luminaire's reach takes a bound on its candela over this many bands
  // of height in its frame (candelaBoundByHeight), not the table lookup
  // toward p, which would cost more than the whole light sample.
  static constexpr int kLuminaireBands = 32;
  static std::array<float, kLuminaireBands> candelaBoundByHeight(const PhotometricTable& table);
  // The band of a unit direction's local z, −1 ≤ z ≤ 1 (clamped).
  static int heightBand(float z);

  // The area light on a mesh, or -1.
  int lightOfMesh(std::uint32_t mesh) const {
    return mesh < meshLight_.size() ? meshLight_[mesh] : -1;
  }
  // Light l's group, and how many groups there are (at least 1).
  std::uint32_t groupOf(std::size_t l) const { return group_.empty() ? 0 : group_[l]; }
  std::size_t groupCount() const { return groupCount_; }
  // Φ_l(λ), W/nm.
  double power(std::size_t l, double lambda) const;
  // Φ_l(λ) = powerFactorOf(l) · emissionTable(l)(λ): the table (radiance or
  // intensity) and the constant, for exact integrals over the spectrum.
  const SpectrumTable& emissionTable(std::size_t l) const;
  double powerFactorOf(std::size_t l) const { return factor_[l]; }

  LanePowers makeScratch() const;
  void evaluate(const WavelengthSample& lambda, LanePowers& out) const;

  // Chooses a light at the hero and samples a point on it as seen from p,
  // with powers evaluated at the path's wavelengths. std::nullopt when the
  // scene has no light with power at λ_0.
  std::optional<LightSample> sample(const Vec3& p, double uLight, const Vec2& uPoint,
                                    const LanePowers& powers) const;
  // The same into `out`, which it overwrites whole on success; false where
  // the optional one is empty. The path tracer's form: a LightSample is
  // about 150 bytes, and building one to copy it out of an optional cost
  // more than the rest of the light sample (a zeroing and wide copies that
  // stall on their own narrow stores).
  bool sample(const Vec3& p, double uLight, const Vec2& uPoint, const LanePowers& powers, LightSample& out) const;

  // For a BSDF-sampled ray from `from` (the shading point a light sample
  // there would have used) that hit area light `l` at distance d with
  // cos θ_l at the light: P(l | λ_k, from) · pdf_solid_angle, per lane.
  LaneSpectrum pdfOfHit(int l, const Vec3& from, float distance, float cosAtLight, const LanePowers& powers) const;
  // P(l | λ_k, p) per lane.
  LaneSpectrum selection(std::size_t l, const Vec3& p, const LanePowers& powers) const;
  // r_l(p) for every light (the header comment), scaled so that Φ_l r_l is
  // about the irradiance at p facing the light: the exact 1/(4π d²) for a
  // point light and I(θ)/(Φ-factor · d²) for a spot; for a luminaire the
  // bound on its candela at p's height in its frame over its flux and d²
  // (zero only where the table is); for an area light
  // c/(π·faces·max(d², ρ²)), with d to its bounding box's centre, ρ the
  // box's half diagonal and, for a one-sided planar emitter, c its cosine
  // toward p, max(h, ρ)/max(d, ρ) at height h over its plane, and zero
  // behind the plane. Only where reachSelects().
  void reachAt(const Vec3& p, double* reach) const;
  bool reachSelects() const { return byReach_; }
  // Emitted radiance of area light l toward a ray of unit `direction`
  // arriving with cos θ_l (positive on the front face), at the wavelengths
  // powers were evaluated at.
  LaneSpectrum emittedRadiance(int l, float cosAtLight, const Vec3& direction, const LanePowers& powers) const;

 private:
  std::vector<Light> lights_;
  std::vector<double> factor_;  // powerFactor per light
  // What reachAt needs per light: r = scale / max(d², radius2) with d to
  // `centre`; for a one-sided planar emitter times its cosine toward p, and
  // zero clearly behind its plane; for a spot times its falloff, for a
  // luminaire times its band's candela bound.
  struct Reach {
    Vec3 centre{0.0f};
    float radius2 = 0.0f;     // an area light's bounding box half diagonal ρ, squared; 0 for delta lights
    float radius = 0.0f;      // ρ
    Vec3 planeNormal{0.0f};   // a one-sided planar emitter's (its first triangle's), toward its emitting side
    float planeSlack = 0.0f;  // the plane's rounding: how far behind it a point must be to see only back faces
    float planeTilt = 0.0f;   // the largest |n_t − n| over its triangles, which adds tilt · (d + ρ) to the slack
    bool cosine = false;      // a one-sided planar emitter: weigh by its cosine toward p, cull behind it
    double scale = 0.0;       // 1 / (π · faces) for an area light, 1 / Φ_l-factor for a delta light
    enum Kind : std::uint8_t { kPlain, kSpot, kLuminaire } kind = kPlain;  // lights_[l] is a spot, a luminaire
    std::array<float, kLuminaireBands> bands{};  // a luminaire's candelaBoundByHeight
  };
  bool directional_ = false;  // a spot or a luminaire among the lights
  std::vector<Reach> reach_;
  // Σ_m r_m Φ_m(λ_k) per lane, and P(l | λ_k) from it.
  LaneSpectrum reachWeightedTotal(const double* reach, const LanePowers& powers) const;
  LaneSpectrum selectionGiven(std::size_t l, const double* reach, const LanePowers& powers) const;
  bool byReach_ = false;
  std::vector<int> meshLight_;
  const std::vector<TriangleMesh>* meshes_ = nullptr;
  std::vector<std::uint32_t> group_;  // per light; empty: all in group 0
  std::size_t groupCount_ = 1;
};

}  // namespace phosphor
