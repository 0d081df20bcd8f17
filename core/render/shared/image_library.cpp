#include "core/render/shared/image_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <system_error>

namespace phosphor {
namespace {

constexpr const char* kModule = "libphosphor_oiio.so";

// Beside the executable (the build's bin/), else in the installed lib/phosphor/.
std::filesystem::path modulePath() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) return kModule;  // the loader's own search
  const std::filesystem::path beside = exe.parent_path() / kModule;
  if (std::filesystem::exists(beside, ec)) return beside;
  return exe.parent_path().parent_path() / "lib" / "phosphor" / kModule;
}

const ImageLibrary* load() {
  const std::filesystem::path path = modulePath();
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) {
    const char* why = dlerror();
    throw std::runtime_error("cannot load " + path.string() + " (OpenImageIO, for textures, false colour and text): " +
                             (why ? why : "unknown error"));
  }
  auto entry = reinterpret_cast<ImageLibraryEntry>(dlsym(module, "phosphorImageLibrary"));
  if (!entry) throw std::runtime_error(path.string() + ": no phosphorImageLibrary entry point");
  return entry();  // the module stays loaded for the process
}

}  // namespace

const ImageLibrary& imageLibrary() {
  static const ImageLibrary* library = load();
  return *library;
}

}  // namespace phosphor
