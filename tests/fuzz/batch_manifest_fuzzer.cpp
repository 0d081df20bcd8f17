// libFuzzer target: batch manifests and their base scenes (issue 15). The
// input is a manifest, optionally followed by "\n---\n" and a base scene;
// both are written to a scratch folder beside links to data/scenes, so a
// manifest may name the shipped scenes or "base.json". Checked: reading the
// manifest (nesting, vary keys), building every job's scene and parsing it,
// the way `phosphor batch` validates jobs before rendering.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>

#include "core/scene/scene_parser.h"
#include "fuzz_expect.h"
#include "spectral/data_directory.h"
#include "tools/batch_manifest.h"

using namespace phosphor;

namespace {
std::optional<SpectrumCatalog> catalog;
std::filesystem::path scratch;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  catalog = SpectrumCatalog::load(dataDirectory());
  scratch = std::filesystem::temp_directory_path() / ("phosphor-manifest-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  for (const auto& entry : std::filesystem::directory_iterator(dataDirectory() / "scenes")) {
    std::error_code ec;
    std::filesystem::create_symlink(entry.path(), scratch / entry.path().filename(), ec);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t split = text.find("\n---\n");
  std::ofstream(scratch / "manifest.json", std::ios::binary | std::ios::trunc) << text.substr(0, split);
  std::filesystem::remove(scratch / "base.json");
  if (split != std::string_view::npos)
    std::ofstream(scratch / "base.json", std::ios::binary) << text.substr(split + 5);
  fuzz::readExpectingOnlyInputErrors([&] {
    BatchManifest m = readBatchManifest(scratch / "manifest.json");
    std::size_t count = 1;
    for (const BatchParameter& p : m.parameters) count *= p.values.size();
    if (count > 64) return;  // the combinations, not the reader, would cost the time
    for (const BatchJob& job : m.jobs()) parseSceneText(job.scene.dump(2), job.name, m.baseScene.parent_path(), *catalog);
  });
  return 0;
}
