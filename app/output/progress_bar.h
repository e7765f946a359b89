// The progress of a long run on stderr.
#pragma once

#include <functional>
#include <string>

namespace gsp::app {

// A bar redrawn in place on a terminal; a line every quarter otherwise (a log
// or a pipe). Call it with the fraction done, 0 to 1.
std::function<void(double)> progressBar(const std::string& label);

}  // namespace gsp::app
