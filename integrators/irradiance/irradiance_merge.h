#pragma once
// Reading sensor results back (the JSON of irradiance_report.h, written
// with 17 significant digits so that it round-trips) and merging the parts
// of a measurement split by sample range. A sample's batch depends only on
// its index (irradiance_measurement.h), so each part holds spp_p / B
// samples of every batch b: per point, channel and batch the merged batch
// mean is the parts' batch means weighted by those counts, and the mean
// and standard error follow from the merged batch means
// (meanAndErrorFromBatches), exactly what one run over all the samples
// computes.

#include <filesystem>
#include <vector>

#include "integrators/irradiance/irradiance_results.h"

namespace phosphor {

// Throws std::runtime_error naming the file for anything unreadable.
IrradianceResults readIrradianceJson(const std::filesystem::path& path);

// Parts must have the same sensors, channels, seed and number of batches,
// and disjoint sample ranges; otherwise std::runtime_error naming the part.
IrradianceResults mergeIrradiance(const std::vector<IrradianceResults>& parts,
                                  const std::vector<std::string>& names);

}  // namespace phosphor
