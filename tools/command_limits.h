#pragma once
// Checks of command-line values shared by the commands: ranges taken from
// the scene rules (core/scene/setting_ranges.h), so that `--max-depth 0` is
// refused with the words a scene's "max_depth": 0 gets, and the memory a
// render needs, estimated before anything is allocated.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/scene/params/param_range.h"

namespace phosphor {

// Throws std::runtime_error "FLAG must be RANGE, found VALUE".
void checkFlagRange(std::string_view flag, double value, const Interval& allowed);

// Bytes a render of width × height pixels with `channels` film channels
// needs at its peak (the film's double sums and counts, then the float
// copies made to write the EXR and the previews); an estimate, within
// some ten per cent.
std::uint64_t renderBytes(int width, int height, std::size_t channels);

// Throws std::runtime_error "WHAT: the render would need about 1.09 TiB of
// memory (...), more than this machine's 23.5 GiB" when it does; `what`
// names the flag or the scene key that set the resolution.
void checkRenderMemory(const std::string& what, int width, int height, std::size_t channels);

// "LO:HI" as two finite decimal numbers (their order is the caller's to
// check), or std::runtime_error
// "FLAG takes LO:HI in UNITS, for example EXAMPLE" (no third field, no hex,
// no NaN).
struct FlagRange {
  double lo = 0.0, hi = 0.0;
};
FlagRange parseFlagRange(const std::string& flag, const std::string& text, const std::string& unitsAndExample);

// Whether `text` is a decimal number as the scene file writes them (an
// optional sign, digits, an optional fraction and exponent); `whole`
// allows digits only. No hex, no octal, no "1e" or "."; nan and inf are
// numbers here, for the commands to refuse by name.
bool isDecimalNumber(std::string_view text, bool whole);

// "1.5 GiB", "512 MiB".
std::string formatBytes(double bytes);

}  // namespace phosphor
