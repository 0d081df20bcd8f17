#pragma once
// Sample indices are 32-bit (the sampler hashes (seed, pixel, sample)): a
// range past 2^32 - 1 would wrap onto sample 0 and repeat samples that
// another part already took, which a merge would then count twice.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace phosphor {

inline constexpr std::uint64_t kSampleIndexCount = std::uint64_t(1) << 32;

// Throws naming `who` (a flag or a file) when [first, first + count)
// leaves the sample indices.
inline void requireSampleRange(std::uint64_t first, std::uint64_t count, const std::string& who) {
  if (first < kSampleIndexCount && count <= kSampleIndexCount - first) return;
  throw std::runtime_error(who + ": samples " + std::to_string(first) + " to " + std::to_string(first + count - 1) +
                           " pass the last sample index, 4294967295 (indices are 32-bit)");
}

}  // namespace phosphor
