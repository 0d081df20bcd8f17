#include "photometric_file.h"

#include "spectral/input_error.h"
#include "spectral/input_files.h"
#include "spectral/text.h"

namespace phosphor {

bool isPhotometricFileName(const std::filesystem::path& path) {
  std::string ext = lowercase(path.extension().string());
  return ext == ".ies" || ext == ".ldt";
}

PhotometricFile readPhotometricFile(const std::filesystem::path& path) {
  std::string ext = lowercase(path.extension().string());
  if (ext != ".ies" && ext != ".ldt")
    throw InputError(path.string(), 0, "not a photometric file: expected the extension .ies (IES LM-63) or .ldt (EULUMDAT)");
  std::string text = readInputFile(path, "photometric file", kMaxPhotometryBytes);
  return ext == ".ies" ? parseIesFile(text, path.string()) : parseEulumdatFile(text, path.string());
}

}  // namespace phosphor
