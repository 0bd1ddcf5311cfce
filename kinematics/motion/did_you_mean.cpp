#include "kinematics/motion/did_you_mean.hpp"

#include <algorithm>

namespace kinviz {

namespace {

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

std::size_t commonPrefix(std::string_view a, std::string_view b) {
  std::size_t n = 0;
  while (n < a.size() && n < b.size() && a[n] == b[n]) ++n;
  return n;
}

}  // namespace

int editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1])) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates) {
  const int limit = name.size() <= 3 ? 1 : 2;
  std::optional<std::string> best;
  int best_distance = limit;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    // The distance is at least the difference in length; skip the quadratic table then.
    const std::size_t longer = std::max(name.size(), c.size());
    if (longer - std::min(name.size(), c.size()) > static_cast<std::size_t>(limit)) continue;
    const int dist = editDistance(name, c);
    if (dist >= static_cast<int>(name.size()) || dist > best_distance) continue;
    // Ties go to the candidate sharing the longer prefix ("sinn": "sin" before "sign").
    if (best && dist == best_distance && commonPrefix(name, c) <= commonPrefix(name, *best))
      continue;
    best = c;
    best_distance = dist;
  }
  return best;
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
  const auto best = closestName(name, candidates);
  return best ? " (did you mean '" + *best + "'?)" : std::string();
}

}  // namespace kinviz
