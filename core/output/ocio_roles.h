#pragma once
// The colour spaces and the display that a render's outputs need, found in
// any OpenColorIO config the way OCIO means them to be found: by role and
// by the config's own defaults first, then by the names of Phosphor's
// config (data/ocio/config.ocio). A studio config thus works without flags.
//
//   what the film holds (CIE XYZ, D65)  role cie_xyz_d65_interchange, else "CIE-XYZ-D65"
//   the EXR's R, G, B                   role scene_linear, else "ACEScg"
//   the preview                         the config's default display and that display's default view

#include <OpenColorIO/OpenColorIO.h>

#include <filesystem>
#include <optional>
#include <string>

namespace phosphor {

// A config as the outputs use it: where it is (--ocio-config, else $OCIO,
// else Phosphor's; spectral/data_directory.h), the config loaded and
// checked (ocio_files.h), and the space of the film's XYZ.
struct OutputConfig {
  std::filesystem::path path;
  OCIO_NAMESPACE::ConstConfigRcPtr config;
  std::string xyz;
};
OutputConfig loadOutputConfig(const std::optional<std::filesystem::path>& chosen);

// Throw std::runtime_error naming the config and the role when neither the
// role nor the fallback name is there.
std::string filmXyzSpace(const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::filesystem::path& configPath);
std::string sceneLinearSpace(const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::filesystem::path& configPath);

// Throw std::runtime_error naming the config when it has no display, or the
// display no view.
std::string defaultDisplay(const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::filesystem::path& configPath);
std::string defaultView(const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::filesystem::path& configPath,
                        const std::string& display);

}  // namespace phosphor
