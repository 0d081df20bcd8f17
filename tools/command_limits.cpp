#include "command_limits.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "spectral/text.h"

namespace phosphor {

void checkFlagRange(std::string_view flag, double value, const Interval& allowed) {
  if (!allowed.contains(value))
    throw std::runtime_error(fmt::format("{} must be {}, found {}", flag, allowed.describe(), formatNumber(value)));
}

std::uint64_t renderBytes(int width, int height, std::size_t channels) {
  // Per pixel: the film's sums (8 bytes a channel) and count (4); at the
  // end the mean image (4 a channel), the EXR's pixels and the writer's
  // copy of them (4 a channel each, plus RGB, XYZ and the count: 28), and
  // a preview's RGB (12).
  const std::uint64_t perPixel = 8 * channels + 4 + 3 * 4 * channels + 2 * 28 + 12;
  return std::uint64_t(width) * std::uint64_t(height) * perPixel;
}

bool isDecimalNumber(std::string_view t, bool whole) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::string_view rest = t.substr(i);
  if (!whole && (rest == "nan" || rest == "inf" || rest == "infinity")) return true;
  auto digits = [&] {
    std::size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    return i - start;
  };
  std::size_t mantissa = digits();
  if (whole) return mantissa > 0 && i == t.size();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

FlagRange parseFlagRange(const std::string& flag, const std::string& text, const std::string& unitsAndExample) {
  auto fail = [&] { return std::runtime_error(flag + " " + text + ": takes LO:HI in " + unitsAndExample); };
  std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw fail();
  std::string lo = text.substr(0, colon), hi = text.substr(colon + 1);
  if (!isDecimalNumber(lo, false) || !isDecimalNumber(hi, false)) throw fail();
  FlagRange r{std::strtod(lo.c_str(), nullptr), std::strtod(hi.c_str(), nullptr)};
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) throw fail();
  return r;
}

std::string formatBytes(double bytes) {
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  return u == 0 ? fmt::format("{:.0f} bytes", bytes) : fmt::format("{:.3g} {}", bytes, units[u]);
}

void checkRenderMemory(const std::string& what, int width, int height, std::size_t channels) {
  long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0) return;  // unknown: let the allocation decide
  double available = double(pages) * double(pageSize);
  double needed = double(renderBytes(width, height, channels));
  if (needed > available)
    throw std::runtime_error(fmt::format(
        "{}: the render would need about {} of memory ({}x{} pixels, {} channels), more than this machine's {}",
        what, formatBytes(needed), width, height, channels, formatBytes(available)));
}

}  // namespace phosphor
