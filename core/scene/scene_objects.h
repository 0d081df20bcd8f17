#pragma once
// The parts of a scene file that are lists of things: materials, shapes and
// lights (scene_objects.cpp). Internal to scene_parser.cpp.

#include <vector>

#include "core/scene/params/param_set.h"
#include "core/scene/scene_description.h"
#include "core/scene/spectrum_value.h"

namespace phosphor {

// The "materials" object: name → material, in file order.
std::vector<MaterialDesc> parseMaterials(const ParamSet& materials, const SpectrumResolver& spectra);

// One element of the "shapes" array; `materials` resolves the names.
ShapeDesc parseShape(const ParamSet& shape, const std::vector<MaterialDesc>& materials,
                     const SpectrumResolver& spectra);

// One element of the "lights" array, appended to the scene's point or spot lights.
void parseLight(const ParamSet& light, const SpectrumResolver& spectra, SceneDescription& scene);

}  // namespace phosphor
