#pragma once
// The film channels of light groups (README "Light groups"). With two or
// more groups the film holds, after the sensor's own channels (the
// beauty), one block per group g in Scene::lightGroups() order:
// "group.<name>.<c>" for every sensor channel c before the spectral bins
// (X, Y, Z and the extra channels; bins are not split by group). With one
// group there are no blocks, and the film is what it always was.

#include <string>
#include <vector>

#include "core/render/scene.h"
#include "spectral/sensor.h"

namespace phosphor {

inline std::string groupChannelName(const std::string& group, const std::string& channel) {
  return kLightGroupPrefix + group + "." + channel;
}

// How many of the sensor's channels each group repeats: those before its
// spectral bins (withSpectralBins appends the bins, named "S0.…").
inline std::size_t groupedChannelCount(const Sensor& sensor) {
  std::size_t n = 0;
  while (n < sensor.size() && sensor.channels()[n].name.rfind("S0.", 0) != 0) ++n;
  return n;
}

// The number of group blocks: 0 with a single group.
inline std::size_t groupBlockCount(const Scene& scene) {
  return scene.lightGroups().size() > 1 ? scene.lightGroups().size() : 0;
}

// The film's channels: the sensor's, then the groups' blocks.
inline std::vector<std::string> filmChannelsOf(const Scene& scene) {
  std::vector<std::string> channels;
  for (const SensorChannel& c : scene.sensor().channels()) channels.push_back(c.name);
  if (groupBlockCount(scene) == 0) return channels;
  const std::size_t perGroup = groupedChannelCount(scene.sensor());
  for (const std::string& g : scene.lightGroups())
    for (std::size_t c = 0; c < perGroup; ++c) channels.push_back(groupChannelName(g, scene.sensor().channels()[c].name));
  return channels;
}

}  // namespace phosphor
