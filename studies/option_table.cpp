#include "option_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace gsp::studies {

std::string keywordOfFlag(const std::string& flag) {
  std::string k = flag.rfind("--", 0) == 0 ? flag.substr(2) : flag;
  std::replace(k.begin(), k.end(), '-', '_');
  return k;
}

std::string numberWords(double v) { return fmt::format("{:g}", v); }

std::string exactNumber(double v) { return fmt::format("{}", v); }

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text) {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  return parts;
}

}  // namespace gsp::studies
