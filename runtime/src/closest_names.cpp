#include "gsp/closest_names.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <utility>

namespace gsp {

namespace {

// Levenshtein distance, small words only.
std::size_t edits(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string join_or(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i ? " or " : "") + names[i];
  return s;
}

}  // namespace

std::vector<std::string> closestNames(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string w = lower(word);
  std::vector<std::pair<std::size_t, std::string>> near;
  for (const std::string& c : candidates) {
    const std::string l = lower(c);
    const std::size_t d = edits(w, l);
    // Two edits, or one in four letters for long names; a case slip is no edit.
    const std::size_t allowed = std::max<std::size_t>(2, l.size() / 4);
    if (d <= allowed || (w.size() >= 3 && l.rfind(w, 0) == 0)) near.emplace_back(d, c);
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> names;
  for (const auto& [d, c] : near)
    if (names.size() < 3) names.push_back(c);
  return names;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::vector<std::string> names = closestNames(word, candidates);
  if (names.empty()) return "";
  return " (did you mean " + join_or(names) + "?)";
}

}  // namespace gsp
