#include "core/scene/scene_inputs.h"

#include <algorithm>
#include <sstream>

#include "spectral/input_files.h"

namespace phosphor {

InputHashes hashSceneInputs(const SceneDescription& scene) {
  InputHashes out;
  for (const std::filesystem::path& f : scene.inputFiles) {
    // The largest of the limits its reader applies (a CSV or JSON is smaller).
    std::uintmax_t limit = f.extension() == ".obj" ? kMaxMeshBytes : kMaxTextureBytes;
    out.push_back({f.string(), hashHex(hashInputFile(f, "scene input", limit))});
  }
  return out;
}

std::string combinedInputHash(const InputHashes& inputs) {
  std::uint64_t h = kFnv1aBasis;
  for (const InputHash& i : inputs) h = fnv1a64(i.hash + " " + i.file + "\n", h);
  return hashHex(h);
}

std::string encodeInputHashes(const InputHashes& inputs) {
  std::string out;
  for (const InputHash& i : inputs) out += i.hash + " " + i.file + "\n";
  return out;
}

InputHashes decodeInputHashes(const std::string& text) {
  InputHashes out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 18 || line[16] != ' ') continue;
    out.push_back({line.substr(17), line.substr(0, 16)});
  }
  return out;
}

std::string describeInputChange(const InputHashes& then, const InputHashes& now, const std::string& thenLabel,
                                const std::string& nowLabel) {
  auto find = [](const InputHashes& list, const std::string& file) {
    return std::find_if(list.begin(), list.end(), [&](const InputHash& i) { return i.file == file; });
  };
  for (const InputHash& n : now) {
    auto t = find(then, n.file);
    if (t == then.end()) return n.file + " is read " + nowLabel + " but not " + thenLabel;
    if (t->hash != n.hash)
      return n.file + " differs (content hash " + t->hash + " " + thenLabel + ", " + n.hash + " " + nowLabel + ")";
  }
  for (const InputHash& t : then)
    if (find(now, t.file) == now.end()) return t.file + " is read " + thenLabel + " but not " + nowLabel;
  return "";
}

std::string describeInputChange(const std::string& then, const std::string& now, const std::string& thenLabel,
                                const std::string& nowLabel) {
  if (then.empty() != now.empty())
    return "no content hashes of the inputs are recorded " + (then.empty() ? thenLabel : nowLabel) +
           " (an older Phosphor?)";
  std::string change = describeInputChange(decodeInputHashes(then), decodeInputHashes(now), thenLabel, nowLabel);
  if (change.empty() && then != now) return "its inputs were read in another order";
  return change;
}

}  // namespace phosphor
