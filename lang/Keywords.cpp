// SPDX-License-Identifier: GPL-3.0-or-later
#include "lang/Keywords.h"

#include <algorithm>

#include "lang/Parser.h"
#include "lang/Statements.h"

namespace btsynth::lang {

const std::vector<std::string_view>& statementKeywords() {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> w(kStatementKeywords.begin(), kStatementKeywords.end());
    std::sort(w.begin(), w.end());
    return w;
  }();
  return words;
}

const std::vector<std::string_view>& allKeywords() {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> w = statementKeywords();
    for (std::string_view option :
         {"3d",     "box",     "bt",      "by",       "cell",  "cycle",   "cycles",
          "cylinder", "eff",   "emits",   "every",    "facts", "false",   "missions",
          "moves",  "pre",     "radius",  "s",        "sec",   "seconds", "size",
          "speed",  "steps",   "takes",   "tick",    "ticks",    "top",   "true",    "view",
          "chases", "in",
          "winning", "with",   "yaw"})
      w.push_back(option);
    std::sort(w.begin(), w.end());
    w.erase(std::unique(w.begin(), w.end()), w.end());
    return w;
  }();
  return words;
}

namespace {

// Optimal string alignment distance: Levenshtein plus adjacent swaps.
size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::optional<std::string_view> closestWord(std::string_view word,
                                            const std::vector<std::string_view>& candidates) {
  // Short words tolerate one slip, longer ones two; "x" suggests nothing.
  size_t allowed = word.size() <= 3 ? 1 : 2;
  std::optional<std::string_view> best;
  size_t bestDistance = allowed + 1;
  for (std::string_view c : candidates) {
    size_t gap = c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (gap > allowed) continue;   // also keeps a huge identifier from costing time
    size_t distance = editDistance(word, c);
    if (distance < bestDistance && distance < std::max(word.size(), c.size())) {
      best = c;
      bestDistance = distance;
    }
  }
  return best;
}

std::string quoted(std::string_view word) {
  constexpr size_t kMax = 32;
  if (word.size() <= kMax) return "'" + std::string(word) + "'";
  size_t cut = kMax;
  while (cut > 0 && (static_cast<unsigned char>(word[cut]) & 0xC0) == 0x80) --cut;
  return "'" + std::string(word.substr(0, cut)) + "...'";
}

std::string quotedList(const std::vector<std::string_view>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += quoted(words[i]);
  }
  return out;
}

}  // namespace btsynth::lang
