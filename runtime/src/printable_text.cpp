#include "gsp/printable_text.h"

namespace gsp {

namespace {

bool is_control(unsigned char c, bool keep_layout) {
  if (keep_layout && (c == '\t' || c == '\n' || c == '\r')) return false;
  return c < 0x20 || c == 0x7f;
}

bool is_c1(unsigned char lead, unsigned char next) { return lead == 0xc2 && next >= 0x80 && next <= 0x9f; }

void append_escape(std::string& out, unsigned char c) {
  static const char* const hex = "0123456789abcdef";
  out += "\\x";
  out += hex[c >> 4];
  out += hex[c & 15];
}

}  // namespace

void appendPrintable(std::string& out, std::string_view text, bool keep_layout) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (i + 1 < text.size() && is_c1(c, static_cast<unsigned char>(text[i + 1]))) {
      append_escape(out, c);
      append_escape(out, static_cast<unsigned char>(text[++i]));
    } else if (is_control(c, keep_layout)) {
      append_escape(out, c);
    } else {
      out += static_cast<char>(c);
    }
  }
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  appendPrintable(out, text, false);
  return out;
}

bool isPrintable(std::string_view text, bool keep_layout) {
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (is_control(c, keep_layout) || c == 0xc2) return false;
  }
  return true;
}

}  // namespace gsp
