#pragma once
// The identity of a scene's content: the scene file and every file it reads
// (spectrum CSVs, OBJ meshes, textures), each with the FNV-1a 64-bit hash
// of its bytes (spectral/input_files.h; it notices an edit, it is not
// cryptographic). Renders, measurements and batch markers record it, so
// that a resume, a merge or a batch rerun refuses (or redoes) work whose
// inputs changed, naming the file. Built-in spectra are Phosphor's own data
// and are covered by phosphor:version instead.

#include <string>
#include <vector>

#include "core/scene/scene_description.h"

namespace phosphor {

struct InputHash {
  std::string file;  // absolute
  std::string hash;  // 16 hex digits
  bool operator==(const InputHash&) const = default;
};
using InputHashes = std::vector<InputHash>;

// Reads every file of scene.inputFiles again (the bounded reader).
InputHashes hashSceneInputs(const SceneDescription& scene);
// One hash over the whole list, paths and hashes: 16 hex digits.
std::string combinedInputHash(const InputHashes& inputs);

// "HASH PATH" lines (an EXR attribute), and back; malformed lines are
// skipped, so a damaged record differs rather than fails.
std::string encodeInputHashes(const InputHashes& inputs);
InputHashes decodeInputHashes(const std::string& text);

// Empty when the lists agree; otherwise what differs, naming the first
// file: "/s/lamp.csv differs (content hash 1f.. then, 9a.. now)". The
// labels say where each list comes from ("then", "in a.exr").
std::string describeInputChange(const InputHashes& then, const InputHashes& now,
                                const std::string& thenLabel = "then", const std::string& nowLabel = "now");
// The same for two encoded records; one missing (an output of an older
// Phosphor) is a difference too.
std::string describeInputChange(const std::string& then, const std::string& now,
                                const std::string& thenLabel = "then", const std::string& nowLabel = "now");

// The attribute (EXR) and key (results JSON) that hold the record.
inline constexpr const char* kInputsAttribute = "phosphor:inputs";
inline constexpr const char* kSceneHashAttribute = "phosphor:sceneHash";

}  // namespace phosphor
