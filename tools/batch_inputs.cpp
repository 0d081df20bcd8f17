#include "batch_inputs.h"

#include "builtin_catalog.h"
#include "core/scene/scene_inputs.h"
#include "core/scene/scene_parser.h"
#include "spectral/input_files.h"

namespace phosphor {
namespace {

InputHashes fromJson(const nlohmann::json& list) {
  InputHashes out;
  if (!list.is_array()) return out;
  for (const nlohmann::json& f : list)
    if (f.is_object() && f.value("file", nlohmann::json()).is_string() && f.value("fnv1a64", nlohmann::json()).is_string())
      out.push_back({f["file"].get<std::string>(), f["fnv1a64"].get<std::string>()});
  return out;
}

}  // namespace

nlohmann::json batchJobInputs(const BatchManifest& m, const BatchJob& job) {
  const std::string scene = job.scene.dump(2) + "\n";  // as writeJobScene writes it
  InputHashes inputs = {
      {m.file.string(), hashHex(hashInputFile(m.file, "manifest", kMaxJsonBytes))},
      {m.baseScene.string(), hashHex(hashInputFile(m.baseScene, "scene file", kMaxJsonBytes))},
      {job.name + "/scene.json", hashHex(fnv1a64(scene))},
  };
  InputHashes files =
      hashSceneInputs(parseSceneText(scene, job.name + "/scene.json", m.baseScene.parent_path(), builtinCatalog()));
  inputs.insert(inputs.end(), files.begin(), files.end());
  nlohmann::json out = nlohmann::json::array();
  for (const InputHash& i : inputs) out.push_back({{"file", i.file}, {"fnv1a64", i.hash}});
  return out;
}

std::string batchInputsChange(const nlohmann::json& marker, const nlohmann::json& current) {
  if (!marker.is_object() || !marker.contains("inputs"))
    return "its complete.json records no content hashes of its inputs";
  return describeInputChange(fromJson(marker["inputs"]), fromJson(current));
}

}  // namespace phosphor
