#include "util/suggest.hpp"

#include <algorithm>

namespace polydem {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // d[i][j]: distance between the first i characters of a and the first j of b.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closest_word(const std::string& word, const std::vector<std::string>& candidates) {
  // Words longer than any candidate by far are not typos; the limit also bounds the work.
  if (word.empty() || word.size() > 64) return "";
  const std::size_t allowed = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& candidate : candidates) {
    if (candidate == word) continue;
    std::size_t distance = edit_distance(word, candidate);
    if (word.size() >= 3 && candidate.rfind(word, 0) == 0) distance = std::min(distance, allowed);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string available_words(const std::string& word, const std::vector<std::string>& candidates) {
  std::string text = " (available: ";
  for (std::size_t k = 0; k < candidates.size(); ++k) text += (k == 0 ? "" : ", ") + candidates[k];
  const std::string closest = closest_word(word, candidates);
  if (!closest.empty()) text += "; did you mean '" + closest + "'?";
  return text + ")";
}

}  // namespace polydem
