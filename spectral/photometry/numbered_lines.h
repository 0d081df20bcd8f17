#pragma once
// Text split into lines that remember their numbers, and the strict number
// parse both photometric readers share (no NaN, no Inf, no trailing text).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phosphor {

struct NumberedLine {
  int number = 0;         // 1-based
  std::string_view text;  // without the line ending, trimmed of spaces
};

// Every line of `text` (a leading UTF-8 byte-order mark dropped; \r\n and
// \n both end a line).
std::vector<NumberedLine> splitNumberedLines(std::string_view text);

std::string_view trimSpaces(std::string_view s);

// The whole of `s` as a finite double; nullopt with `why` set otherwise
// ("is not a number", "is not finite", "is out of range").
std::optional<double> parseFiniteNumber(std::string_view s, std::string& why);

}  // namespace phosphor
