#pragma once
// Loading an OpenColorIO config, the one way every output and texture does
// it, and the files it reads besides itself: the LUTs of its
// FileTransforms. OpenColorIO opens them itself, so a LUT that is a FIFO or
// /dev/zero would block or fill memory; each is put through the regular-file
// checks of spectral/input_files.h first.

#include <OpenColorIO/OpenColorIO.h>

#include <filesystem>

namespace phosphor {

// Throws InputError naming the LUT (and the config) when one that the
// config's colour spaces, looks, view or named transforms refer to is not a
// regular file of at most 1 GiB. LUTs the config cannot find are left to
// OpenColorIO's own error, when a transform uses them.
void requireConfigFiles(const OCIO_NAMESPACE::ConstConfigRcPtr& config, const std::filesystem::path& configPath);

// The config at `path`, read as an input (a regular file of bounded size),
// its LUTs checked, and validated by OpenColorIO. Throws std::runtime_error
// "PATH: no such OpenColorIO config" or "PATH: not a usable OpenColorIO
// config: WHY", and InputError for a file that is not a regular one.
OCIO_NAMESPACE::ConstConfigRcPtr loadOcioConfig(const std::filesystem::path& path);

}  // namespace phosphor
