// Keeps control characters that came from input (a robot name, a file's
// bytes quoted in a message) from reaching the terminal raw: while a
// TerminalSafeOutput lives, std::cout and std::cerr write every C0 control
// but tab, newline and carriage return, DEL, and the C1 controls (UTF-8
// C2 80..C2 9F) as the text \xNN, so no escape sequence can recolour,
// retitle or rewrite the user's terminal. Other UTF-8 passes unchanged.
#pragma once

#include <memory>
#include <ostream>
#include <streambuf>
#include <string>

namespace gsp::app {

// `text` with the same escapes, for messages built before printing.
std::string terminalSafe(const std::string& text);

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
