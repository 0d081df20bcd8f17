#pragma once
// The allowed ranges of the settings that a scene file and the command line
// both set, in one place: the scene parser checks "render.max_depth"
// against kMaxDepthRange and `phosphor render --max-depth` checks against
// the same, so a value one of them refuses the other refuses too, with the
// same words ("must be at least 1, found 0").

#include "core/scene/params/param_range.h"

namespace phosphor {

inline constexpr Interval kSppRange = atLeast(1);              // render.spp, --spp
inline constexpr Interval kMaxDepthRange = atLeast(1);         // render.max_depth, --max-depth
inline constexpr Interval kSeedRange = closedInterval(0.0, 4294967295.0);  // render.seed, --seed
inline constexpr Interval kReuseBlockRange = closedInterval(1, 8);         // render.reuse_block, --reuse-block
inline constexpr Interval kBranchesRange = closedInterval(1, 16);          // render.branches, --branches
inline constexpr Interval kCmisEpsilonRange = closedInterval(0.0, 1.0);  // render.cmis_epsilon, --cmis-epsilon
inline constexpr Interval kResolutionRange = atLeast(1);       // camera.resolution, --resolution
inline constexpr Interval kSpectralBinsRange = closedInterval(1, 400);     // sensors.spectral_bins.count, --spectral-bins
// A light group's weight is a dimmer (0 off, 1 as rendered); 10^6 keeps a
// relit pixel within a float for any render Phosphor writes (radiance under
// 10^20 per nm, exposure.h), so relight never writes Inf.
inline constexpr Interval kGroupWeightRange = closedInterval(0.0, 1e6);  // batch lighting weights, relight --group

}  // namespace phosphor
