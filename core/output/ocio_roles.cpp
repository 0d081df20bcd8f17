#include "core/output/ocio_roles.h"

#include <stdexcept>

#include "core/render/shared/ocio_files.h"
#include "spectral/data_directory.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

// The space a role names (Config::getColorSpace resolves roles and
// aliases), else the space of Phosphor's config that plays it.
std::string spaceByRole(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& path, const char* role,
                        const char* fallback, const char* what) {
  if (config->hasRole(role))
    if (OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(role)) return cs->getName();
  if (OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(fallback)) return cs->getName();
  throw std::runtime_error(path.string() + ": the config has no role '" + role + "' and no colour space '" + fallback +
                           "' for " + what);
}

}  // namespace

OutputConfig loadOutputConfig(const std::optional<std::filesystem::path>& chosen) {
  OutputConfig c;
  c.path = ocioConfigPath(chosen);
  c.config = loadOcioConfig(c.path);
  c.xyz = filmXyzSpace(c.config, c.path);
  return c;
}

std::string filmXyzSpace(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& path) {
  return spaceByRole(config, path, OCIO::ROLE_INTERCHANGE_DISPLAY, "CIE-XYZ-D65", "the CIE XYZ (D65) that the film holds");
}

std::string sceneLinearSpace(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& path) {
  return spaceByRole(config, path, OCIO::ROLE_SCENE_LINEAR, "ACEScg", "the EXR's scene-linear R, G, B");
}

std::string defaultDisplay(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& path) {
  const char* display = config->getDefaultDisplay();
  if (!display || !*display) throw std::runtime_error(path.string() + ": the config has no display for the preview");
  return display;
}

std::string defaultView(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& path,
                        const std::string& display) {
  const char* view = config->getDefaultView(display.c_str());
  if (!view || !*view)
    throw std::runtime_error(path.string() + ": display '" + display + "' has no view for the preview");
  return view;
}

}  // namespace phosphor
