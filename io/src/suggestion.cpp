#include "mrtsltp/io/suggestion.hpp"

#include <algorithm>

namespace mrtsltp::io {

namespace {

// Edits (insertions, deletions, substitutions, and swaps of neighbours) that turn a into b: the
// optimal string alignment distance.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& known) {
  for (const std::string& candidate : known) {
    if (candidate.size() > word.size() && candidate.compare(0, word.size(), word) == 0 &&
        (candidate[word.size()] == '_' || candidate[word.size()] == '.')) {
      return candidate;
    }
  }
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const std::string& k : known) {
    // The distance is at least the difference in length: skip without building the table, which
    // also keeps a huge word (a key from a file) from costing time or memory.
    const std::size_t length_difference =
        word.size() > k.size() ? word.size() - k.size() : k.size() - word.size();
    if (length_difference >= best_distance) continue;
    const std::size_t d = edit_distance(word, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& known) {
  const std::optional<std::string> near = nearest_name(word, known);
  return near ? "; did you mean '" + *near + "'?" : "";
}

}  // namespace mrtsltp::io
