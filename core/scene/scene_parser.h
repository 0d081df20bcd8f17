#pragma once
// JSON scene files to the typed SceneDescription (scene_description.h); the
// format is documented in docs/scene-format.md.
//
// Every problem is an InputError whose what() is one line,
// "FILE:LINE: MESSAGE": JSON syntax, a duplicate, unknown or unused key, an
// ill-typed or out-of-range value, a missing required key (camera, at least
// one shape), an unknown type, material, spectrum or sensor, a bad spectrum
// file (its own file:line follows the scene's), a singular transform.
// Relative paths resolve against the scene file's folder.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/scene/scene_description.h"
#include "spectral/spectrum_catalog.h"

namespace phosphor {

// Built-in spectra and sensors come from `catalog`, which the caller loads
// once (SpectrumCatalog::load(dataDirectory())) and hands to everything that
// reads built-ins: the parser, the Scene, the irradiance measurement.
SceneDescription parseSceneFile(const std::filesystem::path& path, const SpectrumCatalog& catalog);
// The same, with relative paths resolved against `baseDir` instead of the
// file's folder (a batch job's scene, written beside its outputs, refers to
// files beside the base scene).
SceneDescription parseSceneFile(const std::filesystem::path& path, const std::filesystem::path& baseDir,
                                const SpectrumCatalog& catalog);

// `origin` names the text in messages and becomes SceneDescription::file;
// relative paths resolve against `baseDir`.
SceneDescription parseSceneText(std::string_view text, const std::string& origin,
                                const std::filesystem::path& baseDir,
                                const SpectrumCatalog& catalog);

}  // namespace phosphor
