// Text from input (robot names, paths, a file's bytes quoted in a message)
// made safe to print: control characters become visible \xNN escapes, so
// input can neither send a terminal escape sequence nor forge a line of
// output. The controls are C0 (below 0x20), DEL and C1 (UTF-8 C2 80 to
// C2 9F); other UTF-8 passes unchanged.
#pragma once

#include <string>
#include <string_view>

namespace gsp {

// `text` with every control as \xNN, tab and newline included.
std::string printable(std::string_view text);

// Appends `text` to `out` escaped; with `keep_layout`, tab, newline and
// carriage return pass (for a whole output, whose lines are its own).
void appendPrintable(std::string& out, std::string_view text, bool keep_layout);

// Whether appendPrintable would copy `text` unchanged; a trailing C2 counts
// as a change (the next byte decides it).
bool isPrintable(std::string_view text, bool keep_layout);

}  // namespace gsp
