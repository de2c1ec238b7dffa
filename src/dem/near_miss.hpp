// "Did you mean": the name among the allowed ones that a mistyped name most likely meant, for
// the messages that refuse an unknown key, preset, material or group (aluminum for aluminium,
// muS for mu_s). Case and '-'/'_' are ignored; a candidate must be within a third of the
// name's length in edits (at least one), so that an unrelated name suggests nothing.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace repose {

namespace near_miss_detail {

inline std::string folded(const std::string& s) {
  std::string f;
  for (char c : s)
    if (c != '-' && c != '_') f += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return f;
}

// Levenshtein distance with adjacent transpositions counted as one edit.
inline std::size_t edits(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace near_miss_detail

// The closest allowed name, or "" when none is close.
inline std::string nearest_name(const std::string& given, const std::vector<std::string>& allowed) {
  using namespace near_miss_detail;
  const std::string g = folded(given);
  const std::size_t limit = std::max<std::size_t>(1, g.size() / 3);
  std::string best;
  std::size_t best_edits = limit + 1;
  for (const std::string& a : allowed) {
    const std::size_t e = edits(g, folded(a));
    if (e < best_edits && a != given) {
      best = a;
      best_edits = e;
    }
  }
  return best;
}

// " (did you mean 'X'?)" for a message, or "".
inline std::string did_you_mean(const std::string& given, const std::vector<std::string>& allowed) {
  const std::string n = nearest_name(given, allowed);
  return n.empty() ? "" : " (did you mean '" + n + "'?)";
}

}  // namespace repose
