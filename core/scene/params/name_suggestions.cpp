#include "core/scene/params/name_suggestions.h"

#include <algorithm>

#include "spectral/text.h"

namespace phosphor {
namespace {

// Levenshtein distance, two rows.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::vector<std::string> similarNames(std::string_view name,
                                      const std::vector<std::string>& candidates,
                                      std::size_t limit) {
  std::string key = lowercase(name);
  std::size_t allowed = std::max<std::size_t>(1, key.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const std::string& c : candidates) {
    std::string lc = lowercase(c);
    std::size_t d = editDistance(key, lc);
    bool prefix = key.size() >= 2 && (lc.rfind(key, 0) == 0 || key.rfind(lc, 0) == 0);
    if (d <= allowed || prefix) scored.emplace_back(d, c);
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& s : scored)
    if (out.size() < limit) out.push_back(s.second);
  return out;
}

}  // namespace phosphor
