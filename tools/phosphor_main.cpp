// phosphor: the command-line program. Every error is one line on stderr and a
// non-zero exit code.

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>

#include "core/version.h"
#include "batch_command.h"
#include "compare_command.h"
#include "measure_command.h"
#include "merge_command.h"
#include "render_command.h"
#include "spectrum_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"Phosphor: a spectral renderer for peaky light"};
  app.set_version_flag("--version", [] {
    return std::string("phosphor ") + phosphor::version() + "\n" + phosphor::dependencyVersions();
  });
  app.require_subcommand(0, 1);

  std::string kind;
  CLI::App* spectra = app.add_subcommand("spectra", "List the built-in spectra and sensors");
  spectra->add_option("--kind", kind, "Only this kind (illuminant, observer, camera, ...)");

  std::string spectrum, observer = "CIE1931-2";
  CLI::App* info = app.add_subcommand("info", "Describe a spectrum: range, rows, XYZ, chromaticity");
  info->add_option("spectrum", spectrum, "A built-in name (see 'spectra') or a CSV file")->required();
  info->add_option("--observer", observer, "Observer for the colorimetry")->capture_default_str();

  phosphor::RenderCommandOptions render;
  CLI::App* renderCmd = app.add_subcommand("render", "Render a scene file to an EXR");
  renderCmd->add_option("scene", render.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  renderCmd->add_option("-o,--output", render.output, "Output EXR (or a .png: the preview only)")->required();
  renderCmd->add_option("--preview", render.preview, "Also write a display-referred PNG through OpenColorIO");
  renderCmd->add_option("--ocio-config", render.ocioConfig, "OpenColorIO config (default: $OCIO, else Phosphor's)");
  renderCmd->add_option("--colorspace", render.colorspace, "Scene-linear OCIO colour space of the EXR's R, G, B (default ACEScg)");
  renderCmd->add_option("--compression", render.compression, "EXR compression: zip, piz, dwaa or none")
      ->capture_default_str();
  renderCmd->add_flag("--half", render.half, "Half-float EXR pixels (default float)");
  renderCmd->add_option("--spectral-bins", render.spectralBins, "Also write N spectral channels (JCGT 2021 layout)");
  renderCmd->add_option("--spectral-range", render.spectralRange, "Range of the spectral bins, LO:HI nm")
      ->capture_default_str();
  renderCmd->add_option("--display", render.display, "OCIO display of the preview (default sRGB)");
  renderCmd->add_option("--view", render.view, "OCIO view of the preview (default 'ACES 1.0 - SDR Video')");
  renderCmd->add_option("--exposure", render.exposure, "Preview exposure in stops (default: automatic)");
  renderCmd->add_option("--falsecolor", render.falsecolor, "Also write a false-colour luminance PNG (log cd/m^2, with legend)");
  renderCmd->add_option("--falsecolor-range", render.falsecolorRange, "Luminance range of the false colour, LO:HI cd/m^2 (default: from the image)");
  renderCmd->add_option("--falsecolor-map", render.falsecolorMap, "Colour map: turbo, viridis, inferno, magma or plasma")
      ->capture_default_str();
  renderCmd->add_option("--spp", render.spp, "Samples per pixel (default: the scene's)");
  renderCmd->add_option("--first-sample", render.firstSample,
                         "Sample index of the first pass, for a part of a split render (see merge)");
  renderCmd->add_option("--time", render.seconds, "Time budget in seconds (with --spp: whichever ends first)");
  renderCmd->add_option("--threads", render.threads, "Worker threads (default: all cores)");
  renderCmd->add_option("--seed", render.seed, "Seed of the sampler");
  renderCmd->add_option("--integrator", render.integrator, "Integrator: path or reuse");
  renderCmd->add_option("--reuse-block", render.reuseBlock, "Pixels per side of a path-reuse block, 1 to 8 (default 3)");
  renderCmd->add_option("--wavelengths", render.wavelengths, "Wavelength sampler: hero, visible or cmis");
  renderCmd->add_option("--max-depth", render.maxDepth, "Maximum number of bounces");
  renderCmd->add_option("--dispersion", render.dispersion, "mis (default) or terminate");
  renderCmd->add_option("--technique", render.technique,
                        "Diagnostic: mis (default), or one technique alone, bsdf or nee (same image, more noise)");
  renderCmd->add_option("--resolution", render.resolution, "Override the camera resolution: WIDTH HEIGHT")->expected(2);
  renderCmd->add_option("--cmis-epsilon", render.cmisEpsilon, "Defensive fraction of the cmis pdf (default 0.05)");
  renderCmd->add_flag("-q,--quiet", render.quiet, "No progress line");
  renderCmd->add_flag("--resume", render.resume, "Continue the render in -o (interrupted or shorter) to the budget");

  phosphor::MeasureCommandOptions measure;
  CLI::App* measureCmd = app.add_subcommand("measure", "Measure the scene's irradiance sensors (lighting studies)");
  measureCmd->add_option("scene", measure.scene, "Scene file with a \"sensors\" block")->required();
  measureCmd->add_option("-o,--output", measure.output, "Results JSON (the CSV and grid PNGs go beside it)")
      ->required();
  measureCmd->add_option("--spp", measure.spp, "Samples per sensor point (default: the scene's sensors.spp)");
  measureCmd->add_option("--threads", measure.threads, "Worker threads (default: all cores)");
  measureCmd->add_option("--first-sample", measure.firstSample, "Index of the first sample, for a part (see merge)");
  measureCmd->add_option("--seed", measure.seed, "Seed of the sampler");
  measureCmd->add_option("--wavelengths", measure.wavelengths, "Wavelength sampler: hero, visible or cmis");
  measureCmd->add_option("--max-depth", measure.maxDepth, "Maximum number of bounces");
  measureCmd->add_option("--technique", measure.technique,
                         "Diagnostic: mis (default), or one technique alone, bsdf or nee");
  measureCmd->add_flag("-q,--quiet", measure.quiet, "No summary lines");

  phosphor::BatchCommandOptions batch;
  CLI::App* batchCmd = app.add_subcommand("batch", "Run a sweep of jobs from a manifest (images, sensors, report)");
  batchCmd->add_option("manifest", batch.manifest, "Batch manifest (JSON)")->required();
  batchCmd->add_option("--output", batch.output, "Output folder")->required();
  batchCmd->add_option("--job", batch.job, "Run only this job");
  batchCmd->add_option("--task", batch.task, "Run only this part of a job (a Slurm array index)");
  batchCmd->add_option("--threads", batch.threads, "Worker threads per job (default: all cores)");
  batchCmd->add_flag("--report-only", batch.reportOnly, "Only rebuild the report from finished jobs");
  batchCmd->add_flag("--slurm", batch.slurm, "Write a Slurm array script instead of running");
  batchCmd->add_flag("--submit", batch.submit, "With --slurm: submit it with sbatch");
  batchCmd->add_flag("-q,--quiet", batch.quiet, "No progress lines");

  std::vector<std::string> mergeParts;
  std::string mergeOutput;
  bool mergeQuiet = false;
  CLI::App* mergeCmd = app.add_subcommand("merge", "Combine the parts of a split render (.exr) or measurement (.json)");
  mergeCmd->add_option("parts", mergeParts, "The parts (rendered with --first-sample)")->required();
  mergeCmd->add_option("-o,--output", mergeOutput, "The merged image or results")->required();
  mergeCmd->add_flag("-q,--quiet", mergeQuiet, "No summary line");

  phosphor::CompareOptions compare;
  CLI::App* compareCmd = app.add_subcommand("compare", "Error metrics of an EXR against a reference EXR");
  compareCmd->add_option("image", compare.image, "The image")->required();
  compareCmd->add_option("reference", compare.reference, "The reference")->required();
  compareCmd->add_option("--channel", compare.channel, "Luminance channel")->capture_default_str();
  compareCmd->add_option("--white", compare.whiteLuminance,
                         "Luminance of CIELAB white for CIEDE2000 (default: the reference's 99th percentile)");
  compareCmd->add_flag("--json", compare.json, "JSON instead of a table");

  try {
    app.parse(argc, argv);
    if (*renderCmd) return phosphor::runRender(render);
    if (*compareCmd) return phosphor::runCompare(compare);
    if (*measureCmd) return phosphor::runMeasure(measure);
    if (*batchCmd) return phosphor::runBatch(batch);
    if (*mergeCmd) return phosphor::runMerge(mergeParts, mergeOutput, mergeQuiet);
    if (*spectra) return phosphor::listSpectra(kind);
    if (*info) return phosphor::describeSpectrum(spectrum, observer);
    fmt::print("{}", app.help());
    return 0;
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "phosphor: error: {}\n", e.what());
    return 1;
  }
}
