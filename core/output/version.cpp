#include "version.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <OpenImageIO/imageio.h>
#include <oneapi/tbb/version.h>

#include "core/output/phosphor_version.h"
#include "core/render/embree_scene.h"

namespace phosphor {

const char* version() { return PHOSPHOR_VERSION; }

std::string dependencyVersions() {
  int oiio = OIIO::openimageio_version();  // 20407 for 2.4.7
  std::string out;
  out += "Embree " + embreeVersion() + "\n";
  out += "OpenImageIO " + std::to_string(oiio / 10000) + "." + std::to_string(oiio / 100 % 100) +
         "." + std::to_string(oiio % 100) + "\n";
  out += std::string("OpenColorIO ") + OCIO_NAMESPACE::GetVersion() + "\n";
  out += std::string("OpenEXR ") + OPENEXR_VERSION_STRING + "\n";
  out += std::string("oneTBB ") + TBB_runtime_version() + "\n";
  return out;
}

}  // namespace phosphor
