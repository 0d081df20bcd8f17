// libFuzzer target: the scene parser (line-tracking JSON, every object
// reader, spectra by name, file and inline) and the scene build that follows
// it (meshes, Embree, lights and their photometric scaling, materials, the
// sensor). Relative paths resolve against data/scenes, so the shipped scenes
// are seeds that load their meshes and spectra.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/render/scene.h"
#include "core/scene/scene_parser.h"
#include "fuzz_expect.h"
#include "spectral/data_directory.h"

using namespace phosphor;

namespace {
std::optional<SpectrumCatalog> catalog;
std::filesystem::path sceneDir;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  catalog = SpectrumCatalog::load(dataDirectory());
  sceneDir = dataDirectory() / "scenes";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz::readExpectingOnlyInputErrors([&] {
    SceneDescription desc = parseSceneText(text, "fuzz.json", sceneDir, *catalog);
    Scene scene(desc, *catalog);
    fuzz::expect(scene.triangleCount() > 0, "a built scene has triangles");
  });
  return 0;
}
