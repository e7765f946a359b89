#include "terminal_safe_output.h"

#include <iostream>

namespace gsp::app {

namespace {

bool is_c0_or_del(unsigned char c) { return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f; }

bool plain(const char* s, std::streamsize n) {
  for (std::streamsize i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (is_c0_or_del(c) || c == 0xc2) return false;
  }
  return true;
}

void append_escape(std::string& out, unsigned char c) {
  static const char* const hex = "0123456789abcdef";
  out += "\\x";
  out += hex[c >> 4];
  out += hex[c & 15];
}

}  // namespace

// Forwards to the stream's own buffer, escaping as it goes. A C1 control's
// lead byte 0xC2 is held until the next byte shows what it starts.
class TerminalSafeOutput::Filter : public std::streambuf {
 public:
  explicit Filter(std::streambuf* target) : target_(target) {}
  ~Filter() override { flushPending(); }

 protected:
  int_type overflow(int_type ch) override {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    const char c = traits_type::to_char_type(ch);
    return xsputn(&c, 1) == 1 ? ch : traits_type::eof();
  }

  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (!pending_lead_ && plain(s, n)) return target_->sputn(s, n);  // the common case: nothing to escape
    std::string out;
    out.reserve(static_cast<std::size_t>(n) + 8);
    for (std::streamsize i = 0; i < n; ++i) {
      const auto c = static_cast<unsigned char>(s[i]);
      if (pending_lead_) {
        pending_lead_ = false;
        if (c >= 0x80 && c <= 0x9f) {
          append_escape(out, 0xc2);
          append_escape(out, c);
          continue;
        }
        out += static_cast<char>(0xc2);
      }
      if (c == 0xc2) {
        pending_lead_ = true;
      } else if (is_c0_or_del(c)) {
        append_escape(out, c);
      } else {
        out += static_cast<char>(c);
      }
    }
    const auto size = static_cast<std::streamsize>(out.size());
    return target_->sputn(out.data(), size) == size ? n : 0;
  }

  int sync() override {
    flushPending();
    return target_->pubsync();
  }

 private:
  void flushPending() {
    if (pending_lead_) target_->sputc(static_cast<char>(0xc2));
    pending_lead_ = false;
  }

  std::streambuf* target_;
  bool pending_lead_ = false;
};

std::string terminalSafe(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    if (c == 0xc2 && next >= 0x80 && next <= 0x9f) {
      append_escape(out, c);
      append_escape(out, next);
      ++i;
    } else if (is_c0_or_del(c)) {
      append_escape(out, c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

TerminalSafeOutput::TerminalSafeOutput()
    : out_(std::make_unique<Filter>(std::cout.rdbuf())),
      err_(std::make_unique<Filter>(std::cerr.rdbuf())),
      saved_out_(std::cout.rdbuf(out_.get())),
      saved_err_(std::cerr.rdbuf(err_.get())) {}

TerminalSafeOutput::~TerminalSafeOutput() {
  std::cout.flush();
  std::cerr.flush();
  std::cout.rdbuf(saved_out_);
  std::cerr.rdbuf(saved_err_);
}

}  // namespace gsp::app
