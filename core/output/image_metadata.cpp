#include "core/output/image_metadata.h"

#include <fmt/core.h>

#include <climits>

namespace phosphor {

MetadataValue countValue(std::uint64_t count) {
  if (count <= std::uint64_t(INT_MAX)) return int(count);
  return double(count);
}

std::string metadataText(const MetadataValue& value) {
  struct Text {
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(int v) const { return fmt::format("{}", v); }
    std::string operator()(float v) const { return fmt::format("{}", v); }
    std::string operator()(double v) const {
      // Counts beyond an int are written as doubles: print them whole.
      if (v == double(std::uint64_t(v)) && v < 9007199254740992.0) return fmt::format("{}", std::uint64_t(v));
      return fmt::format("{}", v);
    }
    std::string operator()(const Matrix44& m) const {
      std::string s;
      for (float v : m) {
        if (!s.empty()) s += ' ';
        s += fmt::format("{}", v);
      }
      return s;
    }
  };
  return std::visit(Text{}, value);
}

}  // namespace phosphor
