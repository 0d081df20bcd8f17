#pragma once
// Reads the scene's "sensors" block (core/scene/irradiance_sensors.h). Errors
// name the file, line and key: a grid whose width axis lies along its
// normal, a zero normal, a repeated name, a spacing larger than the grid.

#include "core/scene/irradiance_sensors.h"
#include "core/scene/params/param_set.h"

namespace phosphor {

IrradianceSensorsDesc parseIrradianceSensors(const ParamSet& sensors);

}  // namespace phosphor
