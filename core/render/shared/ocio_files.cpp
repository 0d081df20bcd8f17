#include "core/render/shared/ocio_files.h"

#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectral/input_error.h"
#include "spectral/input_files.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

constexpr std::uintmax_t kMaxLutBytes = std::uintmax_t(1) << 30;

// OpenColorIO logs each warning about a config every time it reads the
// config or builds a processor (the ACES configs made for 2.1 name inactive
// display spaces that 2.1.2 warns about dozens of times per render). Say
// each once, in Phosphor's warning format.
void logOnce(const char* message) {
  static std::mutex mutex;
  static std::set<std::string> said;
  std::string text = message;
  const std::string prefix = "[OpenColorIO Warning]: ";
  if (text.rfind(prefix, 0) == 0) text.erase(0, prefix.size());
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::lock_guard<std::mutex> lock(mutex);
  if (said.insert(text).second) std::fprintf(stderr, "phosphor: warning: OpenColorIO: %s\n", text.c_str());
}

void collectFiles(const OCIO::ConstTransformRcPtr& t, std::vector<std::string>& files) {
  if (!t) return;
  if (auto group = OCIO::DynamicPtrCast<const OCIO::GroupTransform>(t)) {
    for (int i = 0; i < group->getNumTransforms(); ++i) collectFiles(group->getTransform(i), files);
  } else if (auto file = OCIO::DynamicPtrCast<const OCIO::FileTransform>(t)) {
    if (file->getSrc()) files.push_back(file->getSrc());
  }
}

}  // namespace

void requireConfigFiles(const OCIO::ConstConfigRcPtr& config, const std::filesystem::path& configPath) {
  std::vector<std::string> sources;
  for (int i = 0; i < config->getNumColorSpaces(); ++i) {
    OCIO::ConstColorSpaceRcPtr cs = config->getColorSpace(config->getColorSpaceNameByIndex(i));
    if (!cs) continue;
    collectFiles(cs->getTransform(OCIO::COLORSPACE_DIR_TO_REFERENCE), sources);
    collectFiles(cs->getTransform(OCIO::COLORSPACE_DIR_FROM_REFERENCE), sources);
  }
  for (int i = 0; i < config->getNumLooks(); ++i) {
    OCIO::ConstLookRcPtr look = config->getLook(config->getLookNameByIndex(i));
    if (!look) continue;
    collectFiles(look->getTransform(), sources);
    collectFiles(look->getInverseTransform(), sources);
  }
  for (int i = 0; i < config->getNumViewTransforms(); ++i) {
    OCIO::ConstViewTransformRcPtr vt = config->getViewTransform(config->getViewTransformNameByIndex(i));
    if (!vt) continue;
    collectFiles(vt->getTransform(OCIO::VIEWTRANSFORM_DIR_TO_REFERENCE), sources);
    collectFiles(vt->getTransform(OCIO::VIEWTRANSFORM_DIR_FROM_REFERENCE), sources);
  }
  for (int i = 0; i < config->getNumNamedTransforms(); ++i) {
    OCIO::ConstNamedTransformRcPtr nt = config->getNamedTransform(config->getNamedTransformNameByIndex(i));
    if (!nt) continue;
    collectFiles(nt->getTransform(OCIO::TRANSFORM_DIR_FORWARD), sources);
    collectFiles(nt->getTransform(OCIO::TRANSFORM_DIR_INVERSE), sources);
  }
  OCIO::ConstContextRcPtr context = config->getCurrentContext();
  for (const std::string& src : sources) {
    std::string resolved;
    try {
      resolved = context->resolveFileLocation(src.c_str());
    } catch (const OCIO::Exception&) {
      continue;  // not found: OpenColorIO says so if a transform needs it
    }
    try {
      requireInputFile(resolved, "OpenColorIO LUT", kMaxLutBytes);
    } catch (const InputError& e) {
      throw InputError(configPath.string(), 0, std::string("its LUT ") + e.what());
    }
  }
}

OCIO::ConstConfigRcPtr loadOcioConfig(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": no such OpenColorIO config");
  requireInputFile(path, "OpenColorIO config", kMaxJsonBytes);  // a FIFO would block OpenColorIO
  static std::once_flag logging;
  std::call_once(logging, [] { OCIO::SetLoggingFunction(logOnce); });
  try {
    OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
    requireConfigFiles(config, path);
    config->validate();
    return config;
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(path.string() + ": not a usable OpenColorIO config: " + e.what());
  }
}

}  // namespace phosphor
