#include "terminal_safe_output.h"

#include "gsp/printable_text.h"

#include <iostream>
#include <string>
#include <string_view>

namespace gsp::app {

// Forwards to the stream's own buffer, escaping as it goes. A trailing
// 0xC2 (maybe a C1 control's lead byte) is held until the next write shows
// what it starts.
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
    const std::string_view text(s, static_cast<std::size_t>(n));
    if (pending_.empty() && isPrintable(text, true)) return target_->sputn(s, n);  // the common case
    std::string held = pending_ + std::string(text);
    pending_.clear();
    if (!held.empty() && static_cast<unsigned char>(held.back()) == 0xc2) {
      pending_ = "\xc2";
      held.pop_back();
    }
    std::string out;
    appendPrintable(out, held, true);
    const auto size = static_cast<std::streamsize>(out.size());
    return target_->sputn(out.data(), size) == size ? n : 0;
  }

  int sync() override {
    flushPending();
    return target_->pubsync();
  }

 private:
  void flushPending() {
    if (!pending_.empty()) target_->sputn(pending_.data(), static_cast<std::streamsize>(pending_.size()));
    pending_.clear();
  }

  std::streambuf* target_;
  std::string pending_;
};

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
