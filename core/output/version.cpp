#include "version.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <OpenImageIO/oiioversion.h>
#include <png.h>
#include <oneapi/tbb/version.h>

#include "core/output/phosphor_version.h"
#include "core/render/embree_scene.h"

namespace phosphor {

const char* version() { return PHOSPHOR_VERSION; }

std::string dependencyVersions() {
  std::string out;
  out += "Embree " + embreeVersion() + "\n";
  out += std::string("OpenImageIO ") + OIIO_VERSION_STRING + "\n";
  out += std::string("OpenColorIO ") + OCIO_NAMESPACE::GetVersion() + "\n";
  out += std::string("OpenEXR ") + OPENEXR_VERSION_STRING + "\n";
  out += std::string("oneTBB ") + TBB_runtime_version() + "\n";
  out += std::string("libpng ") + png_get_libpng_ver(nullptr) + "\n";
  return out;
}

}  // namespace phosphor
