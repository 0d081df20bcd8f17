#include "core/render/materials/parameter_checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace phosphor {

void requireCoversMaterialRange(const SpectrumTable& table, const std::string& what) {
  if (table.empty()) throw std::invalid_argument(what + ": the spectrum table is empty");
  if (table.minLambda() > kMaterialLambdaMinNm || table.maxLambda() < kMaterialLambdaMaxNm) {
    std::ostringstream s;
    s << what << ": spectrum '" << table.name() << "' covers " << table.minLambda() << "–"
      << table.maxLambda() << " nm but must cover " << kMaterialLambdaMinNm << "–"
      << kMaterialLambdaMaxNm << " nm";
    throw std::invalid_argument(s.str());
  }
}

void requireValuesWithin(const SpectrumTable& table, double lo, double hi, const std::string& what) {
  if (table.empty()) throw std::invalid_argument(what + ": the spectrum table is empty");
  if (table.minValue() < lo || table.maxValue() > hi) {
    std::ostringstream s;
    s << what << ": spectrum '" << table.name() << "' has values in [" << table.minValue() << ", "
      << table.maxValue() << "], outside [" << lo << ", " << hi << "]";
    throw std::invalid_argument(s.str());
  }
}

void requireValidRoughness(float roughness, const std::string& what) {
  if (!std::isfinite(roughness) || roughness < 0.0f) {
    std::ostringstream s;
    s << what << ": roughness " << roughness << " must be finite and ≥ 0";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace phosphor
