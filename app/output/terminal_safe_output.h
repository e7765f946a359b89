// Keeps control characters that came from input from reaching the terminal
// raw through std::cout and std::cerr: while a TerminalSafeOutput lives,
// both escape them as printable_text.h does (tab, newline and carriage
// return pass), so no message that quotes input can recolour, retitle or
// rewrite the user's terminal. Output through C stdio (fmt::print) passes
// its pieces of input through printable() itself.
#pragma once

#include <memory>
#include <streambuf>

namespace gsp::app {

class TerminalSafeOutput {
 public:
  TerminalSafeOutput();
  ~TerminalSafeOutput();
  TerminalSafeOutput(const TerminalSafeOutput&) = delete;
  TerminalSafeOutput& operator=(const TerminalSafeOutput&) = delete;

 private:
  class Filter;
  std::unique_ptr<Filter> out_, err_;
  std::streambuf *saved_out_, *saved_err_;
};

}  // namespace gsp::app
