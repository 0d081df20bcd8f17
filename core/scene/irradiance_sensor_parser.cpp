#include "irradiance_sensor_parser.h"

#include <cmath>
#include <set>

#include "core/scene/params/param_range.h"
#include "core/scene/setting_ranges.h"

namespace phosphor {
namespace {

Vec3 unitVector(const ParamSet& p, const char* key, std::optional<Vec3> fallback = std::nullopt) {
  std::optional<ParamValue> v = p.find(key);
  if (!v) return *fallback;
  Vec3 d = v->asVec3();
  if (!(glm::length(d) > 0.0f)) v->fail("key '" + std::string(key) + "' must not be zero");
  return glm::normalize(d);
}

// A required direction: "sensor 'eye' has no "normal"" when missing.
Vec3 requiredUnitVector(const ParamSet& p, const char* key, const std::string& owner) {
  if (!p.find(key)) p.fail(owner + " has no \"" + key + "\"");
  return unitVector(p, key);
}

std::string sensorName(const ParamSet& p, std::set<std::string>& names) {
  ParamValue v = p.require("name");
  const std::string& name = v.asString();
  if (name.empty()) v.fail("key 'name' must not be empty");
  if (!names.insert(name).second) v.fail("sensor name '" + name + "' is used twice");
  return name;
}

}  // namespace

IrradianceSensorsDesc parseIrradianceSensors(const ParamSet& s) {
  IrradianceSensorsDesc out;
  out.spp = getIntIn(s, "spp", out.spp, atLeast(1));
  if (std::optional<ParamSet> bins = s.getObject("spectral_bins")) {
    out.spectralBins = getIntIn(*bins, "count", 16, kSpectralBinsRange);
    ParamValue range = bins->require("range");
    std::vector<double> r = range.asNumbers(2);
    if (!(r[0] >= 360.0 && r[1] <= 830.0 && r[0] < r[1]))
      range.fail("key 'range' must be [LO, HI] with 360 <= LO < HI <= 830 nm");
    out.spectralLo = r[0];
    out.spectralHi = r[1];
    bins->finish();
  }
  std::set<std::string> names;
  if (std::optional<ParamValue> points = s.find("points"))
    for (std::size_t i = 0; i < points->size(); ++i) {
      ParamSet p = points->at(i).asObject();
      IrradiancePointDesc d;
      d.where = {p.file(), p.line()};
      d.name = sensorName(p, names);
      d.position = p.requireVec3("position");
      d.normal = requiredUnitVector(p, "normal", "sensor '" + d.name + "'");
      p.finish();
      out.points.push_back(d);
    }
  if (std::optional<ParamValue> grids = s.find("grids"))
    for (std::size_t i = 0; i < grids->size(); ++i) {
      ParamSet g = grids->at(i).asObject();
      IrradianceGridDesc d;
      d.where = {g.file(), g.line()};
      d.name = sensorName(g, names);
      d.center = g.requireVec3("center");
      d.normal = requiredUnitVector(g, "normal", "grid '" + d.name + "'");
      // Default width axis: world x, or z for a grid facing along x.
      Vec3 fallback = std::abs(d.normal.x) > 0.9f ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
      d.widthAxis = unitVector(g, "width_axis", fallback);
      if (glm::length(glm::cross(d.normal, d.widthAxis)) < 1e-3f)
        g.require("width_axis").fail("grid '" + d.name + "': key 'width_axis' lies along the normal");
      ParamValue size = g.require("size");
      std::vector<double> wh = size.asNumbers(2);
      if (!(wh[0] > 0.0 && wh[1] > 0.0)) size.fail("key 'size' must be two positive lengths");
      d.width = float(wh[0]);
      d.height = float(wh[1]);
      if (!g.find("spacing")) g.fail("grid '" + d.name + "' has no \"spacing\"");
      d.spacing = float(getFloatIn(g, "spacing", 0.0, {0.0, 1e30, true, false}));
      if (d.spacing > std::max(d.width, d.height))
        g.require("spacing").fail("grid '" + d.name + "': the spacing is larger than the grid");
      d.columns = std::max(1, int(std::lround(d.width / d.spacing)));
      d.rows = std::max(1, int(std::lround(d.height / d.spacing)));
      if (std::size_t(d.columns) * d.rows > 1000000)
        g.require("spacing").fail("grid '" + d.name + "' would have more than a million points");
      g.finish();
      out.grids.push_back(d);
    }
  if (out.empty()) s.fail("the \"sensors\" block has no points and no grids");
  s.finish();
  return out;
}

}  // namespace phosphor
