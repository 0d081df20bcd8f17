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

// Why angle `a`, read for `field`, cannot follow `before` (the list so
// far) in an angle list within [lo, hi] that must increase; empty when it
// can. `rangeNote` follows the range in the message (" for type C").
std::string nextAngleError(const std::string& field, double a, const std::vector<double>& before, double lo,
                           double hi, const std::string& rangeNote);

}  // namespace phosphor
