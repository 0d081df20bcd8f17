#include "render_command.h"

#include <fmt/core.h>
#include <oneapi/tbb/global_control.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/color_preview.h"
#include "core/exr_output.h"
#include "core/falsecolor_preview.h"
#include "core/render_progress.h"
#include "core/scene.h"
#include "core/sample_range.h"
#include "core/scene_inputs.h"
#include "core/scene_parser.h"
#include "core/version.h"
#include "integrators/path/path_integrator.h"
#include "integrators/reuse/reuse_integrator.h"
#include "resume_render.h"
#include "integrators/wavelength_samplers.h"

namespace phosphor {
namespace {

std::string nowUtc() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

int runRender(const RenderCommandOptions& o) {
  if (o.spp && *o.spp < 1) throw std::runtime_error("--spp must be at least 1, got " + std::to_string(*o.spp));
  if (o.seconds && !(*o.seconds > 0.0)) throw std::runtime_error("--time must be positive (seconds)");
  if (o.threads && *o.threads < 1) throw std::runtime_error("--threads must be at least 1");
  if (o.maxDepth && *o.maxDepth < 0) throw std::runtime_error("--max-depth must be 0 or more");
  if (o.exposure && !std::isfinite(*o.exposure))
    throw std::runtime_error("--exposure must be a finite number of stops");
  if (o.output.empty()) throw std::runtime_error("no output file (-o OUT.exr)");

  // Fail before rendering, not after, when an image could not be written.
  bool pngOnly = std::filesystem::path(o.output).extension() == ".png";
  std::string previewPath = pngOnly ? o.output : o.preview;
  for (const std::string& out : {o.output, o.preview, o.falsecolor}) {
    if (out.empty()) continue;
    std::filesystem::path dir = std::filesystem::absolute(out).parent_path();
    if (!std::filesystem::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0)
      throw std::runtime_error(out + ": the folder " + dir.string() + " does not exist or is not writable");
  }
  PreviewOptions preview;
  if (o.ocioConfig) preview.config = *o.ocioConfig;
  if (o.display) preview.display = *o.display;
  if (o.view) preview.view = *o.view;
  preview.stops = o.exposure;
  if (!previewPath.empty()) validatePreviewOptions(preview);
  ExrColorOptions exrColor;
  if (o.ocioConfig) exrColor.config = *o.ocioConfig;
  if (o.colorspace) exrColor.colorspace = *o.colorspace;
  if (!pngOnly) validateExrColorOptions(exrColor);
  FalseColorOptions falsecolor;
  falsecolor.map = o.falsecolorMap;
  if (!o.falsecolorRange.empty()) {
    double lo = 0, hi = 0;
    char tail = 0;
    if (std::sscanf(o.falsecolorRange.c_str(), "%lf:%lf%c", &lo, &hi, &tail) != 2)
      throw std::runtime_error("--falsecolor-range takes LO:HI in cd/m^2, for example 0.1:1000");
    falsecolor.minLuminance = lo;
    falsecolor.maxLuminance = hi;
  }
  if (!o.falsecolor.empty()) validateFalseColorOptions(falsecolor);
  ExrStorage storage{o.compression, o.half};
  validateExrStorage(storage);

  SceneDescription desc =
      o.sceneBaseDir.empty() ? parseSceneFile(o.scene) : parseSceneFile(o.scene, o.sceneBaseDir);
  RenderSettingsDesc& r = desc.render;
  if (o.integrator) r.integrator = *o.integrator;
  if (o.reuseBlock) r.reuseBlock = *o.reuseBlock;
  if (o.wavelengths) r.wavelengths = *o.wavelengths;
  if (o.dispersion) r.dispersion = *o.dispersion;
  if (o.seed) r.seed = *o.seed;
  if (o.maxDepth) r.maxDepth = *o.maxDepth;
  if (!o.resolution.empty()) {
    if (o.resolution.size() != 2 || o.resolution[0] < 1 || o.resolution[1] < 1)
      throw std::runtime_error("--resolution takes a positive width and height");
    desc.camera.width = o.resolution[0];
    desc.camera.height = o.resolution[1];
    desc.camera.crop = {0, 0, 0, 0};
  }
  if (r.integrator != "path" && r.integrator != "reuse")
    throw std::runtime_error("unknown integrator '" + r.integrator + "' (available: path, reuse)");
  if (r.reuseBlock < 1 || r.reuseBlock > 8) throw std::runtime_error("--reuse-block must be 1 to 8 pixels");

  PathRenderOptions options;
  options.path.maxDepth = r.maxDepth;
  options.path.dispersion = dispersionModeFromName(r.dispersion);
  const std::string technique = o.technique.value_or("mis");
  options.path.technique = techniqueFromName(technique);
  // --time alone renders until the time is up; with --spp too, whichever ends first.
  options.budget.samplesPerPixel = o.spp ? *o.spp : (o.seconds ? 1 << 30 : r.spp);
  options.budget.seconds = o.seconds.value_or(0.0);
  options.seed = r.seed;
  options.budget.firstSample = o.firstSample;
  if (o.firstSample > 0 && o.seconds)
    throw std::runtime_error("--first-sample splits a render by samples: give --spp, not --time");
  options.exposure = desc.camera.exposure;
  options.showProgress = !o.quiet && stderrIsTerminal();

  if (o.spectralBins != 0) {
    double lo = 0, hi = 0;
    if (std::sscanf(o.spectralRange.c_str(), "%lf:%lf", &lo, &hi) != 2 || !(lo < hi))
      throw std::runtime_error("--spectral-range takes LO:HI in nm, for example 380:780");
    if (o.spectralBins < 1 || o.spectralBins > 400) throw std::runtime_error("--spectral-bins must be 1 to 400");
    // Within the colour sensor's range, where every sampler looks.
    if (lo < desc.sensor.minLambda() || hi > desc.sensor.maxLambda())
      throw std::runtime_error(fmt::format("--spectral-range {}:{} must lie within the sensor's {}:{} nm", lo, hi,
                                           desc.sensor.minLambda(), desc.sensor.maxLambda()));
    desc.sensor = withSpectralBins(desc.sensor, o.spectralBins, lo, hi);
  }
  Scene scene(desc);
  if (scene.droppedTriangles() > 0)
    fmt::print(stderr, "phosphor: warning: dropped {} degenerate triangles\n", scene.droppedTriangles());
  if (scene.lights().size() == 0) fmt::print(stderr, "phosphor: warning: the scene has no lights\n");
  if (o.cmisEpsilon && !(*o.cmisEpsilon >= 0.0 && *o.cmisEpsilon <= 1.0))
    throw std::runtime_error("--cmis-epsilon must be in [0, 1]");
  double epsilon = o.cmisEpsilon.value_or(kDefaultCmisEpsilon);
  WavelengthDistribution wavelengths = makeWavelengthSampler(r.wavelengths, scene.sensor(), scene.lights(), epsilon);

  const InputHashes inputs = hashSceneInputs(desc);
  // What makes two renders the same render: a resume must match them all.
  const std::map<std::string, std::string> identity = {
      {"phosphor:scene", std::filesystem::absolute(o.scene).string()},
      {"phosphor:integrator", r.integrator},
      {"phosphor:reuseBlock", r.integrator == "reuse" ? std::to_string(r.reuseBlock) : "n/a"},
      {"phosphor:wavelengths", r.wavelengths},
      {"phosphor:cmisEpsilon", r.wavelengths == "cmis" ? fmt::format("{}", epsilon) : "n/a"},
      {"phosphor:dispersion", r.dispersion},
      {"phosphor:technique", technique},
      {"phosphor:seed", std::to_string(r.seed)},
      {"phosphor:maxDepth", std::to_string(r.maxDepth)},
      {"phosphor:sensor", scene.sensor().name()},
      {kInputsAttribute, encodeInputHashes(inputs)},
      {kSceneHashAttribute, combinedInputHash(inputs)},
  };
  std::optional<ResumedRender> resumed;
  if (o.resume) {
    if (pngOnly) throw std::runtime_error("--resume continues an EXR: -o must name the render's .exr");
    if (o.firstSample) throw std::runtime_error("--resume takes the first sample from the image: drop --first-sample");
    resumed = readRenderToResume(o.output, scene, identity);
    int target = options.budget.samplesPerPixel;
    if (int(resumed->samples) >= target) {
      fmt::print(stderr, "phosphor: {} already has {} samples per pixel; nothing to do\n", o.output, resumed->samples);
      return 0;
    }
    options.resume = &resumed->film;
    options.resumeBase = resumed->firstSample;
    options.budget.firstSample = resumed->firstSample + resumed->samples;
    options.budget.samplesPerPixel = target - int(resumed->samples);
  }

  requireSampleRange(options.budget.firstSample, std::uint64_t(options.budget.samplesPerPixel),
                     resumed ? o.output : "--first-sample with --spp");

  std::unique_ptr<tbb::global_control> threadLimit;
  if (o.threads)
    threadLimit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, *o.threads);
  installInterruptHandlers();
  RenderOutcome out = r.integrator == "reuse"
                          ? renderWithReuse(scene, wavelengths, options, ReuseSettings{r.reuseBlock})
                          : renderPathTraced(scene, wavelengths, options);

  const std::uint32_t before = resumed ? resumed->samples : 0;
  ImageMetadata meta(identity.begin(), identity.end());
  meta.insert(meta.begin(), {"phosphor:version", version()});
  const std::pair<std::string, std::string> run[] = {
      {"phosphor:spp", std::to_string(before + std::uint32_t(out.passes))},
      {"phosphor:firstSample", std::to_string(resumed ? resumed->firstSample : o.firstSample)},
      {"phosphor:sppMin", std::to_string(out.film.minCount())},
      {"phosphor:sppMax", std::to_string(out.film.maxCount())},
      {"phosphor:seconds", fmt::format("{:.3f}", out.seconds + (resumed ? resumed->seconds : 0.0))},
      {"phosphor:nonFiniteSamples", std::to_string(out.nonFinite)},
      {"phosphor:interrupted", out.interrupted ? "yes" : "no"},
      {"phosphor:resumed", resumed ? fmt::format("from {} samples per pixel", before) : "no"},
      {"phosphor:units", scene.sensor().units()},
      {"phosphor:date", nowUtc()},
  };
  meta.insert(meta.end(), std::begin(run), std::end(run));
  if (!pngOnly) writeExr(o.output, exrImageFromFilm(out.film, exrColor), meta, storage);
  // The EXR first: a preview that fails must not cost the render.
  if (!previewPath.empty()) writePreviewPng(previewPath, out.film, preview);
  if (!o.falsecolor.empty()) {
    falsecolor.luminanceScale = 1.0 / desc.camera.exposure;
    std::string warning = writeFalseColorPng(o.falsecolor, out.film, falsecolor);
    if (!warning.empty()) fmt::print(stderr, "phosphor: warning: {}: {}\n", o.falsecolor, warning);
  }

  double rate = out.seconds > 0 ? out.paths / out.seconds : 0.0;
  fmt::print(stderr, "phosphor: {}x{}, {} spp in {:.2f} s, {:.3f} Msamples/s, {:.3f} Mrays/s{}{} -> {}\n",
             scene.camera().width(), scene.camera().height(), out.passes, out.seconds, rate * 1e-6,
             out.seconds > 0 ? out.rays / out.seconds * 1e-6 : 0.0,
             out.nonFinite ? fmt::format(", {} non-finite samples discarded", out.nonFinite) : "",
             out.interrupted ? ", interrupted" : "",
             (pngOnly || o.preview.empty() ? o.output : o.output + " and " + o.preview) +
                 (o.falsecolor.empty() ? "" : " and " + o.falsecolor));
  return out.interrupted ? 130 : 0;
}

}  // namespace phosphor
