// Scenario files: the options of `gsp simulate` as TOML, so a run can be
// written down, reviewed and repeated; read and written through the
// options' table (simulate_options.h). The format is documented by example
// in scenarios/paper.toml (the default main job). Given options override
// the file; errors name the file, line, column, key and problem, or the
// flag or keyword that set the value.
#pragma once

#include "option_merge.h"
#include "simulate_options.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gsp::studies {

// "file:line:column: key: problem".
class ScenarioFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scenario file read on top of some options: the result, and where each
// key the file sets was written ("file:line:column"), for later messages.
struct Scenario {
  SimulateOptions options;
  OptionSources where;
};

// Throws ScenarioFileError for TOML syntax errors, unknown keys, wrong
// types or sizes, out-of-range values and options that contradict each
// other once merged with `base` (see findOptionProblem). Relative paths
// (motion.file, robot files) are taken from `base_directory`.
Scenario parseScenarioText(std::string_view text, const std::string& source_name, const SimulateOptions& base = {},
                           const std::string& base_directory = "");
Scenario readScenarioFile(const std::string& path);

// One option a front end gave: its row, and how the user named it.
using GivenOption = GivenRow<SimulateOptions>;

// The defaults, then the scenario file (when `scenario_path` is not empty),
// then the given options (each row's field from `given`); checked once
// merged. Throws ScenarioFileError naming the file line, or OptionError
// naming the flag or keyword, that set the offending value.
SimulateOptions mergedOptions(const std::string& scenario_path, const SimulateOptions& given,
                              const std::vector<GivenOption>& given_rows);

// The scenario as TOML text, after `header` (comment lines, each with "# "):
// every key, so the file repeats the run on its own whatever the defaults
// of a later release; files it names as absolute paths.
std::string scenarioText(const SimulateOptions& o, const std::string& header = "");

// The same scenario as JSON text (for a results' provenance).
std::string scenarioJson(const SimulateOptions& o);

}  // namespace gsp::studies
