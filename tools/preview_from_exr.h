#pragma once
// Previews of a finished EXR (a merged render): its absolute XYZ layers go
// through the same OCIO preview and false-colour code as a render's film.

#include <filesystem>

namespace phosphor {

// `exposure` is the camera's, which the false colour undoes.
void writePreviewsFromExr(const std::filesystem::path& exr, const std::filesystem::path& preview,
                          const std::filesystem::path& falsecolor, double exposure);

}  // namespace phosphor
