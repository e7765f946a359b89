// The runtime's CSV readers' common ground (motion CSV, scatter diagrams,
// recorded runs): a line's fields between commas, each trimmed of spaces,
// tabs and a CR. No quoting: none of these formats has text fields.
#pragma once

#include <string_view>
#include <vector>

namespace gsp::csv {

inline std::string_view trimmed(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && space(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && space(s.back()))
    s.remove_suffix(1);
  return s;
}

inline std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t comma = line.find(',');
    out.push_back(trimmed(line.substr(0, comma)));
    if (comma == std::string_view::npos) return out;
    line.remove_prefix(comma + 1);
  }
}

}  // namespace gsp::csv
