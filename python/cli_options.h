// Python keyword arguments as the CLI's flags of the same names, parsed by
// the CLI's own parser, so that gsp.simulate and gsp.ship_motion take the
// same options as `gsp simulate` and `gsp ship-motion`, with the same
// checks and messages:
//   duration=10          -> --duration=10
//   short_crested=True   -> --short-crested      (False: --short-crested=false)
//   goal=(0, 0, 2.4, 0, 0, 0) -> --goal 0 0 2.4 0 0 0
//   scale=(0.5, "auto")  -> --scale=0.5,auto     (a flag of one value: joined with commas)
//   hs=None              -> the flag's default
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace gsp::python {

namespace py = pybind11;

// Parses `kwargs` into `command` (its options bound to the caller's flags
// struct). A keyword naming no flag, or one of `refused`, is TypeError as
// Python's own; a bad value is ValueError with the CLI's message, which
// names the flag (--duration).
void parseKeywordsAsFlags(CLI::App& command, const py::kwargs& kwargs, const std::string& function,
                          const std::vector<std::string>& refused);

// One line per flag, "  name: description (default ...)", for a docstring.
std::string keywordDocumentation(CLI::App& command, const std::vector<std::string>& refused);

}  // namespace gsp::python
