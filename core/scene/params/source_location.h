#pragma once
#include <string>

namespace phosphor {

// Where a description came from, for error messages after parsing
// ("scene.json:42: light has zero area").
struct SourceLocation {
  std::string file;
  int line = 0;
};

}  // namespace phosphor
