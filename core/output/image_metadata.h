#pragma once
// An image's metadata as typed EXR attributes: numbers as numbers (int,
// float, double), text as strings, matrices as M44f. Round 1 wrote every
// value as a string, so a compositor saw "16" where it expects 16.
//
// Phosphor reads its own headers through ExrHeader (exr_file.h) and
// headerNumber (tools/input_image.h), which also accept the strings of
// round-1 files.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/output/camera_matrices.h"

namespace phosphor {

using MetadataValue = std::variant<std::string, int, float, double, Matrix44>;
using ImageMetadata = std::vector<std::pair<std::string, MetadataValue>>;

// A count as an int when it fits, else a double (exact to 2^53): EXR has
// no unsigned or 64-bit integer attribute.
MetadataValue countValue(std::uint64_t count);

// The value as text, the same way whatever the side: "16", "0.05", "ACEScg".
std::string metadataText(const MetadataValue& value);

}  // namespace phosphor
