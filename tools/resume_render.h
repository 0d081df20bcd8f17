#pragma once
// `phosphor render ... --resume`: the film of a render's own EXR, checked
// against this run's settings, so that the render continues every pixel
// where it stopped (integrators/path/path_integrator.h, resume).

#include <filesystem>
#include <map>
#include <string>

#include "core/output/image_metadata.h"
#include "core/render/film.h"
#include "core/render/scene.h"

namespace phosphor {

struct ResumedRender {
  Film film;
  std::uint32_t firstSample = 0;  // the original render's
  std::uint32_t samples = 0;      // the fewest samples of a pixel in the render window
  double seconds = 0.0;
};

// `settings` are this run's phosphor:* metadata that must match the file's
// (scene, seed, integrator, ...). Throws std::runtime_error naming the file
// and what differs.
ResumedRender readRenderToResume(const std::filesystem::path& exr, const Scene& scene,
                                 const std::map<std::string, MetadataValue>& settings);

}  // namespace phosphor
