#include "core/scene/scene_parser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/scene/emission_value.h"
#include "core/scene/irradiance_sensor_parser.h"
#include "core/scene/params/name_suggestions.h"
#include "core/scene/params/param_range.h"
#include "core/scene/params/param_set.h"
#include "core/scene/scene_objects.h"
#include "core/scene/setting_ranges.h"
#include "core/scene/spectrum_value.h"
#include "spectral/input_error.h"
#include "spectral/text.h"

namespace phosphor {
namespace {

bool isSensorKind(const std::string& kind) {
  return kind == "observer" || kind == "action_spectrum" || kind == "camera";
}

Sensor parseOneSensor(const ParamValue& value, const SpectrumCatalog& catalog) {
  const std::string& name = value.asString();
  std::vector<std::string> sensors;
  for (const CatalogEntry& e : catalog.entries())
    if (isSensorKind(e.kind)) sensors.push_back(e.name);
  const CatalogEntry* entry = catalog.find(name);
  if (!entry) {
    std::vector<std::string> similar = similarNames(name, sensors, 1);
    value.fail("unknown sensor '" + name + "'" +
               (similar.empty() ? "" : " (did you mean '" + similar.front() + "'?)") +
               "; built-in sensors: " + joinNames(sensors));
  }
  if (!isSensorKind(entry->kind))
    value.fail("'" + entry->name + "' is a built-in " + entry->kind +
               ", not a sensor; built-in sensors: " + joinNames(sensors));
  try {
    return catalog.loadSensor(name);
  } catch (const InputError& e) {
    value.fail(value.label() + ": " + e.what());
  }
}

// "sensor": a built-in name, or a list of them: the first gives the main
// channels (a CIE observer for RGB output), the others extra channels.
Sensor parseSensor(const ParamSet& camera, const SpectrumCatalog& catalog) {
  std::optional<ParamValue> value = camera.find("sensor");
  if (!value) return catalog.loadSensor("CIE1931-2");
  if (!value->isArray()) return parseOneSensor(*value, catalog);
  if (value->size() == 0) value->fail("key 'sensor' lists no sensor");
  std::vector<Sensor> sensors;
  for (std::size_t i = 0; i < value->size(); ++i) sensors.push_back(parseOneSensor(value->at(i), catalog));
  try {
    return combineSensors(sensors);
  } catch (const std::invalid_argument& e) {
    value->fail(std::string("key 'sensor': ") + e.what());
  }
}

CameraDesc parseCamera(const ParamSet& c) {
  CameraDesc cam;
  cam.where = {c.file(), c.line()};
  std::string type = c.getChoice("type", "pinhole", {"pinhole", "thin_lens"});
  cam.type = type == "thin_lens" ? CameraDesc::Type::kThinLens : CameraDesc::Type::kPinhole;

  cam.position = c.getVec3("position", cam.position);
  cam.lookAt = c.getVec3("look_at", cam.lookAt);
  cam.up = c.getVec3("up", cam.up);
  Vec3 view = cam.lookAt - cam.position;
  if (glm::length(view) == 0.0f) {
    std::string message = "the camera looks at its own position";
    if (std::optional<ParamValue> at = c.find("look_at")) at->fail(message);
    c.fail(message);
  }
  Vec3 side = glm::cross(glm::normalize(view), cam.up);
  if (!(glm::length(side) > 1e-6f * glm::length(cam.up))) {
    std::string message = "the camera's 'up' is zero or parallel to its view direction";
    if (std::optional<ParamValue> up = c.find("up")) up->fail(message);
    c.fail(message);
  }
  cam.fovDeg = static_cast<float>(getFloatIn(c, "fov", cam.fovDeg, openInterval(0.0, 180.0)));

  if (std::optional<ParamValue> res = c.find("resolution")) {
    res->asInts(2);
    cam.width = intIn(res->at(0), kResolutionRange);
    cam.height = intIn(res->at(1), kResolutionRange);
  }
  if (std::optional<ParamValue> crop = c.find("crop")) {
    std::vector<int> v = crop->asInts(4);
    if (!(0 <= v[0] && v[0] < v[2] && v[2] <= cam.width && 0 <= v[1] && v[1] < v[3] &&
          v[3] <= cam.height))
      crop->fail("key 'crop' [x0, y0, x1, y1] must satisfy 0 <= x0 < x1 <= " +
                 std::to_string(cam.width) + " and 0 <= y0 < y1 <= " + std::to_string(cam.height) +
                 " (the resolution)");
    cam.crop = {v[0], v[1], v[2], v[3]};
  }

  if (cam.type == CameraDesc::Type::kThinLens) {
    // Lengths within what a float scene holds (an aperture of 1e30 made
    // rays that Embree asserts on).
    constexpr Interval kLength{0.0, kMaxSceneCoordinate, true, false};
    cam.apertureRadius = static_cast<float>(numberIn(c.require("aperture_radius"), kLength));
    cam.focusDistance = static_cast<float>(numberIn(c.require("focus_distance"), kLength));
  } else {
    for (const char* key : {"aperture_radius", "focus_distance"})
      if (std::optional<ParamValue> v = c.find(key))
        v->fail("key '" + std::string(key) +
                "' is for thin_lens cameras; this camera is a pinhole (set \"type\": \"thin_lens\")");
  }
  cam.exposure = getFloatIn(c, "exposure", 1.0, kPositive);
  if (cam.exposure < kSmallestExposure || cam.exposure > kLargestExposure)  // beyond, pixels leave float
    c.require("exposure").fail("key 'exposure' must be in [1e-12, 1e12], found " + formatNumber(cam.exposure));
  return cam;
}

// A setting named by a word of its table (render_settings.h).
template <class E>
E getNamed(const ParamSet& r, std::string_view key, E fallback) {
  const std::vector<std::string_view> names = namesOf<E>();
  return *fromName<E>(r.getChoice(key, nameOf(fallback), names));
}

RenderSettings parseRender(const ParamSet& r) {
  RenderSettings s;
  s.spp = getIntIn(r, "spp", s.spp, kSppRange);
  s.maxDepth = getIntIn(r, "max_depth", s.maxDepth, kMaxDepthRange);
  if (std::optional<ParamValue> seed = r.find("seed")) {
    double v = numberIn(*seed, kSeedRange);
    if (v != std::floor(v)) seed->failKind("an integer");
    s.seed = static_cast<std::uint32_t>(v);
  }
  s.integrator = getNamed(r, "integrator", s.integrator);
  s.reuseBlock = getIntIn(r, "reuse_block", s.reuseBlock, kReuseBlockRange);
  s.branches = getIntIn(r, "branches", s.branches, kBranchesRange);
  s.wavelengths = getNamed(r, "wavelengths", s.wavelengths);
  s.cmisEpsilon = getFloatIn(r, "cmis_epsilon", s.cmisEpsilon, kCmisEpsilonRange);
  s.dispersion = getNamed(r, "dispersion", s.dispersion);
  return s;
}

std::vector<std::filesystem::path> inputFilesOf(const SceneDescription& scene, const SpectrumResolver& spectra) {
  std::vector<std::filesystem::path> files = spectra.filesRead();
  auto add = [&files](const std::filesystem::path& f) {
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  for (const ShapeDesc& s : scene.shapes) {
    if (const auto* mesh = std::get_if<MeshFileShape>(&s.geometry)) add(mesh->file);
    if (s.emission && s.emission->photometry) add(s.emission->photometry->file);
  }
  for (const MaterialDesc& m : scene.materials)
    if (const auto* d = std::get_if<DiffuseDesc>(&m.model); d && d->texture) add(d->texture->file);
    else if (const auto* f = std::get_if<FluorescentDesc>(&m.model); f && f->reradiation) add(f->reradiationFile);
  for (const PointLightDesc& p : scene.pointLights)
    if (p.emission.photometry) add(p.emission.photometry->file);
  for (const SpotLightDesc& s : scene.spotLights)
    if (s.emission.photometry) add(s.emission.photometry->file);
  return files;
}

SceneDescription parseScene(const ParamDocument& doc, const std::filesystem::path& file,
                            const std::filesystem::path& baseDir, const SpectrumCatalog& catalog) {
  ParamSet root = doc.rootObject();
  root.checkKeys({"camera", "render", "materials", "shapes", "lights", "sensors"});
  SpectrumResolver spectra(catalog, baseDir);
  SceneDescription scene;
  scene.file = file;

  ParamSet camera = root.requireObject("camera");
  scene.camera = parseCamera(camera);
  scene.sensor = parseSensor(camera, catalog);
  camera.finish();

  if (std::optional<ParamSet> render = root.getObject("render")) {
    scene.render = parseRender(*render);
    render->finish();
  }
  if (std::optional<ParamSet> materials = root.getObject("materials"))
    scene.materials = parseMaterials(*materials, spectra);

  ParamValue shapes = root.require("shapes");
  if (shapes.size() == 0) shapes.fail("key 'shapes' is empty; a scene needs at least one shape");
  for (std::size_t i = 0; i < shapes.size(); ++i)
    scene.shapes.push_back(parseShape(shapes.at(i).asObject(), scene.materials, spectra));

  if (std::optional<ParamValue> lights = root.find("lights"))
    for (std::size_t i = 0; i < lights->size(); ++i)
      parseLight(lights->at(i).asObject(), spectra, scene);
  if (std::optional<ParamSet> sensors = root.getObject("sensors")) scene.sensors = parseIrradianceSensors(*sensors);

  root.finish();
  scene.inputFiles = inputFilesOf(scene, spectra);
  return scene;
}

}  // namespace

SceneDescription parseSceneText(std::string_view text, const std::string& origin,
                                const std::filesystem::path& baseDir,
                                const SpectrumCatalog& catalog) {
  return parseScene(ParamDocument::parse(text, origin), origin, baseDir, catalog);
}

SceneDescription parseSceneFile(const std::filesystem::path& path, const SpectrumCatalog& catalog) {
  return parseSceneFile(path, std::filesystem::absolute(path).lexically_normal().parent_path(), catalog);
}

SceneDescription parseSceneFile(const std::filesystem::path& path, const std::filesystem::path& baseDir,
                                const SpectrumCatalog& catalog) {
  ParamDocument doc = ParamDocument::read(path);  // messages name the path as given
  std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
  SceneDescription scene = parseScene(doc, absolute, baseDir, catalog);
  scene.inputFiles.insert(scene.inputFiles.begin(), absolute);
  return scene;
}

}  // namespace phosphor
