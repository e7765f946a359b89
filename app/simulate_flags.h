// gsp simulate's command-line flags. Each option flag overrides one scenario
// key: the defaults, then the scenario file (--scenario), then the flags
// given.
#pragma once

#include "scenario_file.h"

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace gsp::app {

// A flag and the scenario key it overrides.
struct FlagOverride {
  CLI::Option* option;
  std::string key;
  std::function<void(SimulateOptions&, const SimulateOptions&)> copy;  // the flag's field, from the parsed flags
};

// What the flags parse into; it must outlive the parse.
struct SimulateFlags {
  SimulateOptions given;  // the flags' values (the defaults where not given)
  std::string scenario;   // --scenario, empty when not given
  std::vector<FlagOverride> overrides;
};

// Adds every flag of gsp simulate to `command`, parsing into `flags`.
void addSimulateFlags(CLI::App& command, SimulateFlags& flags);

// The merged options, checked once merged: throws ScenarioFileError naming
// the file line, or std::invalid_argument naming the flag, that set the
// offending value.
SimulateOptions mergedOptions(const SimulateFlags& flags);

// --out as a usable directory before anything runs: created when missing;
// std::invalid_argument naming --out, the path and the OS's reason when it
// is empty, is a file, or cannot be created or written into.
void prepareOutputDirectory(const std::string& out);

}  // namespace gsp::app
