#pragma once
// Where Phosphor finds data/ (spectra, OCIO config, scenes). In order:
//   1. $PHOSPHOR_DATA, if set (an error if it does not hold spectra/index.csv);
//   2. <directory of the executable>/../share/phosphor (an installed tree);
//   3. the source tree's data/ folder this binary was built from.
// Throws std::runtime_error naming every place tried when none has the data.

#include <filesystem>
#include <optional>

namespace phosphor {

std::filesystem::path dataDirectory();

// The OpenColorIO config every colour conversion uses (EXR colour, previews,
// sRGB textures): `chosen` (--ocio-config) when given, else $OCIO when set
// and not empty, else data/ocio/config.ocio.
std::filesystem::path ocioConfigPath(const std::optional<std::filesystem::path>& chosen = std::nullopt);

}  // namespace phosphor
