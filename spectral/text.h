#pragma once
// The text helpers that messages and name lookups share, one copy each:
// ASCII lower case, a list of names, and a number as messages print it.

#include <string>
#include <string_view>

namespace phosphor {

// `s` in ASCII lower case ("FL11" -> "fl11", ".OBJ" -> ".obj").
std::string lowercase(std::string_view s);

// "a, b, c": any range of strings, string views or C strings.
template <class Names>
std::string joinNames(const Names& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// A number as messages show it: up to 12 significant digits, no trailing
// zeros (0.1, 1e+300, 4294967295).
std::string formatNumber(double v);

}  // namespace phosphor
