#include "data_directory.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

namespace phosphor {
namespace {

bool holdsData(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "spectra" / "index.csv", ec);
}

}  // namespace

std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("PHOSPHOR_DATA"); env && *env) {
    if (holdsData(env)) return env;
    throw std::runtime_error(std::string("PHOSPHOR_DATA=") + env +
                             " has no spectra/index.csv; point it at Phosphor's data folder");
  }
  std::string tried;
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "phosphor";
    if (holdsData(installed)) return installed;
    tried += installed.string() + ", ";
  }
  std::filesystem::path source = PHOSPHOR_SOURCE_DATA_DIR;
  if (holdsData(source)) return source;
  tried += source.string();
  throw std::runtime_error("Phosphor's data folder was not found (tried " + tried +
                           "); set PHOSPHOR_DATA to the folder holding spectra/index.csv");
}

std::filesystem::path ocioConfigPath(const std::optional<std::filesystem::path>& chosen) {
  if (chosen) return *chosen;
  if (const char* env = std::getenv("OCIO"); env && *env) return env;
  return dataDirectory() / "ocio" / "config.ocio";
}

}  // namespace phosphor
