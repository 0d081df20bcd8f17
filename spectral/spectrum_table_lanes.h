#pragma once
// A table looked up at all of a path's lanes at once: bit for bit
// SpectrumTable::eval, locate and value at each lane, with the four lanes
// of the default build in one AVX2 vector where the processor has it.
//
// Why: a path looks its tables up at every lane (the lamps' emission, each
// material's reflectance, the sensor's responses), and lane by lane these
// lookups were the largest part of what four lanes cost over one. On a
// uniform grid (most measured tables) the interval is arithmetic, so four
// lanes need one subtraction, multiplication and conversion, and gathers
// for the samples around them.

#include <array>
#include <cstdint>

#include "spectrum_table.h"
#include "wavelength_distribution.h"

namespace phosphor {

// kLanes positions on one table: interval [i - 1, i] and t as in
// SpectrumTable::Position, i = 0 outside the table (value 0).
struct LanePositions {
  alignas(32) std::array<std::int64_t, kLanes> i{};
  alignas(32) std::array<double, kLanes> t{};
};

// out[j] = table.eval(lambda[j]).
void evalLanes(const SpectrumTable& table, const std::array<double, kLanes>& lambda,
               std::array<double, kLanes>& out);

// at.i[j], at.t[j] = table.locate(lambda[j]), or i = 0 where live[j] is false.
void locateLanes(const SpectrumTable& table, const std::array<double, kLanes>& lambda,
                 const std::array<bool, kLanes>& live, LanePositions& at);

// out[j] = table.value(at[j]), for positions located on a table with the
// same wavelengths as this one (the CIE observer's X, Y and Z).
void valueLanes(const SpectrumTable& table, const LanePositions& at, std::array<double, kLanes>& out);

// Whether the calls above take the vector code on this processor (AVX2,
// four lanes); tests compare both with the scalar lookups. Setting
// scalarOnly makes them take the lane-by-lane code.
bool laneLookupsVectorised();
void setLaneLookupsScalarOnly(bool scalarOnly);

}  // namespace phosphor
