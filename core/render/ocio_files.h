#pragma once
// The files an OpenColorIO config reads besides itself: the LUTs of its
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

}  // namespace phosphor
