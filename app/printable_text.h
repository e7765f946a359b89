// Text from input files (robot names, paths) made safe to print: control
// characters become visible escapes, so a file cannot send a terminal
// escape sequence or forge a line of output.
#pragma once

#include <string>
#include <string_view>

namespace gsp::app {

// `text` with each control character (below 0x20, and 0x7f) as \xNN.
std::string printable(std::string_view text);

}  // namespace gsp::app
