#include "numbered_lines.h"

#include "spectral/text.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace phosphor {

std::string_view trimSpaces(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<NumberedLine> splitNumberedLines(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  std::vector<NumberedLine> lines;
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back({++number, trimSpaces(text.substr(pos, end - pos))});
    pos = end + 1;
  }
  return lines;
}

std::optional<double> parseFiniteNumber(std::string_view s, std::string& why) {
  // from_chars takes no '+'; a second sign after it is still an error.
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0.0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range) {
    why = "is out of range";
    return std::nullopt;
  }
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    why = "is not a number";
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    why = "is not finite";
    return std::nullopt;
  }
  return v;
}

std::string nextAngleError(const std::string& field, double a, const std::vector<double>& before, double lo,
                           double hi, const std::string& rangeNote) {
  if (!(a >= lo && a <= hi))
    return field + " is " + formatNumber(a) + ", outside [" + formatNumber(lo) + ", " + formatNumber(hi) + "]" +
           rangeNote;
  if (!before.empty() && !(a > before.back()))
    return field + " is " + formatNumber(a) + ", not greater than the one before (" + formatNumber(before.back()) +
           "): angles must increase";
  return "";
}

}  // namespace phosphor
