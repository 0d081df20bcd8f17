#include "render_command.h"

#include <CLI/CLI.hpp>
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
#include "core/output/camera_matrices.h"
#include "core/output/exr_output.h"
#include "core/output/falsecolor_preview.h"
#include "core/output/render_progress.h"
#include "core/render/scene.h"
#include "core/render/sample_range.h"
#include "core/scene/scene_inputs.h"
#include "core/scene/scene_parser.h"
#include "core/scene/setting_ranges.h"
#include "core/output/version.h"
#include "integrators/job/render_job.h"
#include "integrators/light_group_channels.h"
#include "spectral/text.h"
#include "builtin_catalog.h"
#include "command_limits.h"
#include "output_paths.h"
#include "resume_render.h"

namespace phosphor {
namespace {

// The film's channels: the sensor's, and each light group's
// (integrators/light_group_channels.h), for the memory check before the
// scene is built.
std::size_t filmChannelCount(const SceneDescription& desc) {
  std::size_t groups = lightGroupNames(desc).size();
  return desc.sensor.size() + (groups > 1 ? groups * groupedChannelCount(desc.sensor) : 0);
}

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

CLI::App* addRenderCommand(CLI::App& app, RenderCommandOptions& o) {
  CLI::App* c = app.add_subcommand("render", "Render a scene file to an EXR");
  c->add_option("scene", o.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  c->add_option("-o,--output", o.output, "Output EXR (or a .png: the preview only)")->required();
  c->add_option("--preview", o.preview, "Also write a display-referred PNG through OpenColorIO");
  c->add_option("--ocio-config", o.ocioConfig, "OpenColorIO config (default: $OCIO, else Phosphor's)");
  c->add_option("--colorspace", o.colorspace, "Linear OCIO colour space of the EXR's R, G, B (default: the config's scene_linear role, ACEScg in Phosphor's)");
  c->add_option("--compression", o.compression, "EXR compression: zip, piz, dwaa or none")->capture_default_str();
  c->add_flag("--half", o.half, "Half-float EXR pixels (default float)");
  c->add_option("--spectral-bins", o.spectralBins, "Also write N spectral channels (JCGT 2021 layout)");
  c->add_option("--spectral-range", o.spectralRange, "Range of the spectral bins, LO:HI nm")->capture_default_str();
  c->add_option("--display", o.display, "OCIO display of the preview (default: the config's default display)");
  c->add_option("--view", o.view, "OCIO view of the preview (default: the display's default view)");
  c->add_option("--exposure", o.exposure, "Preview exposure in stops (default: automatic)");
  c->add_option("--falsecolor", o.falsecolor, "Also write a false-colour luminance PNG (log cd/m^2, with legend)");
  c->add_option("--falsecolor-range", o.falsecolorRange,
                "Luminance range of the false colour, LO:HI cd/m^2 (default: from the image)");
  c->add_option("--falsecolor-map", o.falsecolorMap, "Colour map: turbo, viridis, inferno, magma or plasma")
      ->capture_default_str();
  addSampleFlags(*c, o.samples, "Samples per pixel (default: the scene's render.spp)");
  c->add_option("--time", o.seconds, "Time budget in seconds (with --spp: whichever ends first)");
  addRenderSettingsFlags(*c, o.settings, SettingsFlagsFor::kImage);
  c->add_option("--resolution", o.resolution, "Override the camera resolution: WIDTH HEIGHT")->expected(2);
  c->add_flag("-q,--quiet", o.quiet, "No progress line");
  c->add_flag("--resume", o.resume, "Continue the render in -o (interrupted or shorter) to the budget");
  return c;
}

void checkRenderFlags(const RenderCommandOptions& o) {
  // The scene's rules for the same settings (core/scene/setting_ranges.h).
  checkSampleFlags(o.samples);
  if (o.seconds && !(*o.seconds > 0.0)) throw std::runtime_error("--time must be positive (seconds)");
  checkRenderSettingsFlags(o.settings);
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
  preview.display = o.display;
  preview.view = o.view;
  preview.stops = o.exposure;
  if (!previewPath.empty()) validatePreviewOptions(preview);
  ExrColorOptions exrColor;
  if (o.ocioConfig) exrColor.config = *o.ocioConfig;
  exrColor.colorspace = o.colorspace;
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
  const RenderSettings settings = withFlags(desc.render, o.settings);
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

  RenderJob job;
  job.settings = settings;
  // --time alone renders until the time is up; with --spp too, whichever ends first.
  const std::optional<std::uint32_t>& firstSample = o.samples.firstSample;
  job.budget.samplesPerPixel = o.samples.spp ? *o.samples.spp : (o.seconds ? 1 << 30 : settings.spp);
  job.budget.seconds = o.seconds.value_or(0.0);
  job.budget.firstSample = firstSample.value_or(0);
  if (firstSample.value_or(0) > 0 && o.seconds)
    throw std::runtime_error("--first-sample splits a render by samples: give --spp, not --time");
  job.showProgress = !o.quiet && stderrIsTerminal();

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
                    desc.camera.width, desc.camera.height, filmChannelCount(desc));
  Scene scene(desc, catalog);
  if (scene.droppedTriangles() > 0)
    fmt::print(stderr, "phosphor: warning: dropped {} degenerate triangles\n", scene.droppedTriangles());
  if (scene.lights().size() == 0) fmt::print(stderr, "phosphor: warning: the scene has no lights\n");

  const InputHashes inputs = hashSceneInputs(desc);
  // What makes two renders the same render: a resume must match them all.
  // Numbers as numbers (image_metadata.h); a setting that does not apply
  // (the block size of path tracing) is "n/a".
  const std::map<std::string, MetadataValue> identity = {
      {"phosphor:scene", std::filesystem::absolute(o.scene).string()},
      {"phosphor:integrator", nameOf(settings.integrator)},
      {"phosphor:reuseBlock", settings.integrator == IntegratorKind::kReuse ? MetadataValue(int(settings.reuseBlock))
                                                                             : MetadataValue("n/a")},
      {"phosphor:wavelengths", nameOf(settings.wavelengths)},
      {"phosphor:cmisEpsilon", settings.wavelengths == WavelengthSampling::kCmis
                                   ? MetadataValue(float(settings.cmisEpsilon))
                                   : MetadataValue("n/a")},
      {"phosphor:dispersion", nameOf(settings.dispersion)},
      {"phosphor:technique", nameOf(settings.technique)},
      {"phosphor:seed", countValue(settings.seed)},
      {"phosphor:maxDepth", int(settings.maxDepth)},
      // Path reuse does not split (path_tracer.cpp, "Splitting").
      {"phosphor:branches", settings.integrator == IntegratorKind::kPath ? MetadataValue(int(settings.branches))
                                                                          : MetadataValue("n/a")},
      {"phosphor:sensor", scene.sensor().name()},
      // The light groups (one name: no group layers), in the layers' order.
      {"phosphor:lightGroups", joinNames(scene.lightGroups())},
      {kInputsAttribute, encodeInputHashes(inputs)},
      {kSceneHashAttribute, combinedInputHash(inputs)},
  };
  std::optional<ResumedRender> resumed;
  if (o.resume) {
    if (pngOnly) throw std::runtime_error("--resume continues an EXR: -o must name the render's .exr");
    if (firstSample)  // even 0: the image says where it starts
      throw std::runtime_error("--resume takes the first sample from the image: drop --first-sample");
    resumed = readRenderToResume(o.output, scene, identity);
    int target = job.budget.samplesPerPixel;
    if (int(resumed->samples) >= target) {
      fmt::print(stderr, "phosphor: {} already has {} samples per pixel; nothing to do\n", o.output, resumed->samples);
      return 0;
    }
    job.resume = &resumed->film;
    job.resumeBase = resumed->firstSample;
    job.budget.firstSample = resumed->firstSample + resumed->samples;
    job.budget.samplesPerPixel = target - int(resumed->samples);
  }

  requireSampleRange(job.budget.firstSample, std::uint64_t(job.budget.samplesPerPixel),
                     resumed ? o.output : "--first-sample with --spp");

  std::unique_ptr<tbb::global_control> threadLimit;
  if (o.samples.threads)
    threadLimit =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, *o.samples.threads);
  installInterruptHandlers();
  RenderOutcome out = renderScene(scene, job);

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
  const std::pair<std::string, MetadataValue> run[] = {
      {"phosphor:spp", countValue(before + std::uint32_t(out.passes))},
      {"phosphor:firstSample", countValue(resumed ? resumed->firstSample : firstSample.value_or(0))},
      {"phosphor:sppMin", countValue(out.film.minCount())},
      {"phosphor:sppMax", countValue(out.film.maxCount())},
      {"phosphor:seconds", float(out.seconds + (resumed ? resumed->seconds : 0.0))},
      {"phosphor:nonFiniteSamples", countValue(out.nonFinite)},
      {"phosphor:interrupted", out.interrupted ? "yes" : "no"},
      {"phosphor:resumed", resumed ? fmt::format("from {} samples per pixel", before) : "no"},
      {"phosphor:units", scene.sensor().units()},
      {"phosphor:date", nowUtc()},
  };
  meta.insert(meta.end(), std::begin(run), std::end(run));
  const CameraMatrices camera = cameraMatrices(desc.camera);
  meta.push_back({"worldToCamera", camera.worldToCamera});
  meta.push_back({"worldToNDC", camera.worldToNDC});
  // Every output to its hidden temporary first; the outputs are replaced
  // only once all are written, so a preview that fails costs nothing.
  // The preview's display, view and exposure go in the EXR too, so that it
  // can be made again from the file.
  std::optional<PreviewImage> shown;
  if (!previewPath.empty()) {
    shown = renderPreview(out.film, preview);
    meta.push_back({"phosphor:previewDisplay", shown->transform.display});
    meta.push_back({"phosphor:previewView", shown->transform.view});
    meta.push_back({"phosphor:previewStops", float(shown->stops)});
  }
  if (!pngOnly) writeExr(files.stagingPath(o.output), exrImageFromFilm(out.film, exrColor), meta, storage);
  if (shown) writePreviewPng(files.stagingPath(previewPath), *shown, out.film.window().width(), out.film.window().height());
  if (!o.falsecolor.empty()) {
    falsecolor.luminanceScale = 1.0 / desc.camera.exposure;
    std::string warning = writeFalseColorPng(files.stagingPath(o.falsecolor), out.film, falsecolor);
    if (!warning.empty()) fmt::print(stderr, "phosphor: warning: {}: {}\n", o.falsecolor, warning);
  }
  files.commit();

  double rate = out.seconds > 0 ? out.paths / out.seconds : 0.0;
  const PixelWindow& crop = out.film.window();
  fmt::print(stderr, "phosphor: {}x{}{}, {} spp in {:.2f} s, {:.3f} Msamples/s, {:.3f} Mrays/s{}{} -> {}\n",
             scene.camera().width(), scene.camera().height(),
             out.film.holdsWholeImage() ? ""
                 : fmt::format(" (the crop [{}, {}, {}, {}])", crop.x0, crop.y0, crop.x1, crop.y1),
             out.passes, out.seconds, rate * 1e-6,
             out.seconds > 0 ? out.rays / out.seconds * 1e-6 : 0.0,
             out.nonFinite ? fmt::format(", {} non-finite samples discarded", out.nonFinite) : "",
             out.interrupted ? ", interrupted" : "",
             (pngOnly || o.preview.empty() ? o.output : o.output + " and " + o.preview) +
                 (o.falsecolor.empty() ? "" : " and " + o.falsecolor));
  return out.interrupted ? 130 : 0;
}

}  // namespace phosphor
