// gsp simulate's command-line flags: one per row of the options' table
// (studies/simulate_options.cpp), and --scenario. The defaults, then the
// scenario file, then the flags given.
#pragma once

#include "option_flags.h"
#include "scenario_file.h"

#include <memory>
#include <string>

namespace gsp::app {

using studies::SimulateOptions;

// What the flags parse into; it must outlive the parse.
struct SimulateFlags {
  std::string scenario;  // --scenario, empty when not given
  std::unique_ptr<OptionFlags<SimulateOptions>> options;
};

// Adds every flag of gsp simulate to `command`, parsing into `flags`.
void addSimulateFlags(CLI::App& command, SimulateFlags& flags);

// The merged options, checked once merged: throws studies::ScenarioFileError
// naming the file line, or studies::OptionError naming the flag, that set
// the offending value.
SimulateOptions mergedOptions(SimulateFlags& flags);

// --out as a usable directory before anything runs: created when missing;
// std::invalid_argument naming --out, the path and the OS's reason when it
// is empty, is a file, or cannot be created or written into.
void prepareOutputDirectory(const std::string& out);

}  // namespace gsp::app
