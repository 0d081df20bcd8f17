#include "render_command.h"

#include <fmt/core.h>
#include <oneapi/tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/output/color_preview.h"
#include "core/output/exr_output.h"
#include "core/output/falsecolor_preview.h"
#include "core/output/render_progress.h"
#include "core/render/scene.h"
#include "core/render/sample_range.h"
#include "core/scene/scene_inputs.h"
#include "core/scene/scene_parser.h"
#include "core/scene/setting_ranges.h"
#include "core/output/version.h"
#include "integrators/path/path_integrator.h"
#include "integrators/reuse/reuse_integrator.h"
#include "integrators/wavelength_samplers.h"
#include "spectral/text.h"
#include "builtin_catalog.h"
#include "command_limits.h"
#include "output_paths.h"
#include "resume_render.h"

namespace phosphor {
namespace {

bool hasExtension(const std::string& path, const char* extension) {
  return lowercase(std::filesystem::path(path).extension().string()) == extension;
}

std::string nowUtc() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

void checkRenderFlags(const RenderCommandOptions& o) {
  // The scene's rules for the same settings (core/scene/setting_ranges.h).
  if (o.spp) checkFlagRange("--spp", *o.spp, kSppRange);
  if (o.seconds && !(*o.seconds > 0.0)) throw std::runtime_error("--time must be positive (seconds)");
  if (o.threads && *o.threads < 1) throw std::runtime_error("--threads must be at least 1");
  if (o.maxDepth) checkFlagRange("--max-depth", *o.maxDepth, kMaxDepthRange);
  if (o.reuseBlock) checkFlagRange("--reuse-block", *o.reuseBlock, kReuseBlockRange);
  if (o.spectralBins) checkFlagRange("--spectral-bins", *o.spectralBins, kSpectralBinsRange);
  if (!o.resolution.empty()) {
    if (o.resolution.size() != 2) throw std::runtime_error("--resolution takes a width and a height");
    checkFlagRange("--resolution width", o.resolution[0], kResolutionRange);
    checkFlagRange("--resolution height", o.resolution[1], kResolutionRange);
  }
  if (o.exposure && !std::isfinite(*o.exposure))
    throw std::runtime_error("--exposure must be a finite number of stops");
  if (o.output.empty()) throw std::runtime_error("no output file (-o OUT.exr)");

  bool pngOnly = hasExtension(o.output, ".png");
  if (!pngOnly && !hasExtension(o.output, ".exr"))
    throw std::runtime_error("-o " + o.output + ": name an .exr image (or a .png for the preview alone)");
  for (const auto& [flag, path] : {std::pair{"--preview", o.preview}, std::pair{"--falsecolor", o.falsecolor}})
    if (!path.empty() && !hasExtension(path, ".png"))
      throw std::runtime_error(std::string(flag) + " " + path + ": name a .png image");
  if (pngOnly && !o.preview.empty())
    throw std::runtime_error("-o " + o.output + " is the preview already; drop --preview or name an .exr with -o");
}

int runRender(const RenderCommandOptions& o) {
  checkRenderFlags(o);
  // Every output resolved and checked before anything else (output_paths.h):
  // its folder, and that it replaces no input and no other output.
  bool pngOnly = hasExtension(o.output, ".png");
  std::string previewPath = pngOnly ? o.output : o.preview;
  OutputFiles files;
  if (!pngOnly) files.add("-o", o.output);
  if (!previewPath.empty()) files.add(pngOnly ? "-o" : "--preview", previewPath);
  if (!o.falsecolor.empty()) files.add("--falsecolor", o.falsecolor);
  files.protect("the scene", o.scene);
  // The colour configuration is read too (a preview must not replace it).
  if (o.ocioConfig) files.protect("the OCIO config", *o.ocioConfig);
  else if (const char* env = std::getenv("OCIO")) files.protect("the OCIO config ($OCIO)", env);
  if (o.resume) files.protect("the image to resume", o.output, "-o");
  if (!o.outputRoot.empty()) files.confineTo(o.outputRoot);
  files.check();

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
    FlagRange range = parseFlagRange("--falsecolor-range", o.falsecolorRange, "cd/m^2, for example 0.1:1000");
    double lo = range.lo, hi = range.hi;
    falsecolor.minLuminance = lo;
    falsecolor.maxLuminance = hi;
  }
  if (!o.falsecolor.empty()) validateFalseColorOptions(falsecolor);
  ExrStorage storage{o.compression, o.half};
  validateExrStorage(storage);

  const SpectrumCatalog& catalog = builtinCatalog();
  SceneDescription desc = o.sceneBaseDir.empty() ? parseSceneFile(o.scene, catalog)
                                                 : parseSceneFile(o.scene, o.sceneBaseDir, catalog);
  RenderSettingsDesc& r = desc.render;
  if (o.integrator) r.integrator = *o.integrator;
  if (o.reuseBlock) r.reuseBlock = *o.reuseBlock;
  if (o.wavelengths) r.wavelengths = *o.wavelengths;
  if (o.dispersion) r.dispersion = *o.dispersion;
  if (o.seed) r.seed = *o.seed;
  if (o.maxDepth) r.maxDepth = *o.maxDepth;
  // The files the scene reads are inputs too (a mesh, a spectrum CSV).
  protectSceneFiles(files, o.scene, desc.inputFiles);
  files.check();
  if (!o.resolution.empty()) {
    // A crop window is in the scene's pixels; it cannot carry over.
    if (desc.camera.crop[2] > 0)
      throw std::runtime_error(fmt::format("--resolution {} {}: the scene's camera crop [{}, {}, {}, {}] is set for "
                                           "{}x{} pixels; remove the crop or the flag",
                                           o.resolution[0], o.resolution[1], desc.camera.crop[0], desc.camera.crop[1],
                                           desc.camera.crop[2], desc.camera.crop[3], desc.camera.width,
                                           desc.camera.height));
    desc.camera.width = o.resolution[0];
    desc.camera.height = o.resolution[1];
    desc.camera.crop = {0, 0, 0, 0};
  }
  if (r.integrator != "path" && r.integrator != "reuse")
    throw std::runtime_error("unknown integrator '" + r.integrator + "' (available: path, reuse)");

  PathRenderOptions options;
  options.path.maxDepth = r.maxDepth;
  options.path.dispersion = dispersionModeFromName(r.dispersion);
  const std::string technique = o.technique.value_or("mis");
  options.path.technique = techniqueFromName(technique);
  // --time alone renders until the time is up; with --spp too, whichever ends first.
  options.budget.samplesPerPixel = o.spp ? *o.spp : (o.seconds ? 1 << 30 : r.spp);
  options.budget.seconds = o.seconds.value_or(0.0);
  options.seed = r.seed;
  options.budget.firstSample = o.firstSample.value_or(0);
  if (o.firstSample.value_or(0) > 0 && o.seconds)
    throw std::runtime_error("--first-sample splits a render by samples: give --spp, not --time");
  options.exposure = desc.camera.exposure;
  options.showProgress = !o.quiet && stderrIsTerminal();

  if (o.spectralBins) {
    FlagRange range = parseFlagRange("--spectral-range", o.spectralRange, "nm, for example 380:780");
    double lo = range.lo, hi = range.hi;
    if (!(lo < hi)) throw std::runtime_error("--spectral-range " + o.spectralRange + ": LO must be below HI");
    // Within the colour sensor's range, where every sampler looks.
    if (lo < desc.sensor.minLambda() || hi > desc.sensor.maxLambda())
      throw std::runtime_error(fmt::format("--spectral-range {}:{} must lie within the sensor's {}:{} nm", lo, hi,
                                           desc.sensor.minLambda(), desc.sensor.maxLambda()));
    desc.sensor = withSpectralBins(desc.sensor, *o.spectralBins, lo, hi);
  }
  // Refuse a render that cannot fit before allocating it (not std::bad_alloc).
  checkRenderMemory(o.resolution.empty() ? fmt::format("{}:{}: camera resolution [{}, {}]", desc.camera.where.file,
                                                       desc.camera.where.line, desc.camera.width, desc.camera.height)
                                         : fmt::format("--resolution {} {}", desc.camera.width, desc.camera.height),
                    desc.camera.width, desc.camera.height, desc.sensor.size());
  Scene scene(desc, catalog);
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
    if (o.firstSample)  // even 0: the image says where it starts
      throw std::runtime_error("--resume takes the first sample from the image: drop --first-sample");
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

  if (out.interrupted && out.passes == 0) {
    // Not one whole pass: an existing image (a finished render, or the one
    // resumed) is worth more than this one, so every output stays as it was.
    fmt::print(stderr, "phosphor: interrupted before the first pass finished; nothing written{}\n",
               std::filesystem::exists(o.output) ? ", " + o.output + " left as it was" : "");
    return 130;
  }
  const std::uint32_t before = resumed ? resumed->samples : 0;
  ImageMetadata meta(identity.begin(), identity.end());
  meta.insert(meta.begin(), {"phosphor:version", version()});
  const std::pair<std::string, std::string> run[] = {
      {"phosphor:spp", std::to_string(before + std::uint32_t(out.passes))},
      {"phosphor:firstSample", std::to_string(resumed ? resumed->firstSample : o.firstSample.value_or(0))},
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
  // Every output to its hidden temporary first; the outputs are replaced
  // only once all are written, so a preview that fails costs nothing.
  if (!pngOnly) writeExr(files.stagingPath(o.output), exrImageFromFilm(out.film, exrColor), meta, storage);
  if (!previewPath.empty()) writePreviewPng(files.stagingPath(previewPath), out.film, preview);
  if (!o.falsecolor.empty()) {
    falsecolor.luminanceScale = 1.0 / desc.camera.exposure;
    std::string warning = writeFalseColorPng(files.stagingPath(o.falsecolor), out.film, falsecolor);
    if (!warning.empty()) fmt::print(stderr, "phosphor: warning: {}: {}\n", o.falsecolor, warning);
  }
  files.commit();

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
