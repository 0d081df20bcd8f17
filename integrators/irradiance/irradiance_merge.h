#pragma once
// Reading sensor results back (the JSON of irradiance_report.h, written
// with 17 significant digits so that it round-trips) and merging the parts
// of a measurement split by sample range: per point and channel, the
// sample-count weighted mean, and the standard error from the pooled sum
// of squares, Σ_i [SE_i² n_i (n_i − 1) + n_i (m_i − m)²], exactly what one
// run over all the samples computes.

#include <filesystem>
#include <vector>

#include "integrators/irradiance/irradiance_results.h"

namespace phosphor {

// Throws std::runtime_error naming the file for anything unreadable.
IrradianceResults readIrradianceJson(const std::filesystem::path& path);

// Parts must have the same sensors, channels and seed, and disjoint sample
// ranges; otherwise std::runtime_error naming the part.
IrradianceResults mergeIrradiance(const std::vector<IrradianceResults>& parts,
                                  const std::vector<std::string>& names);

}  // namespace phosphor
