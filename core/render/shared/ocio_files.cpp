#include "core/render/shared/ocio_files.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "spectral/input_error.h"
#include "spectral/input_files.h"

namespace OCIO = OCIO_NAMESPACE;

namespace phosphor {
namespace {

constexpr std::uintmax_t kMaxLutBytes = std::uintmax_t(1) << 30;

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
