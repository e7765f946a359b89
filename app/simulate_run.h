// gsp simulate's runs: the robots and the motion the options name, plate 1's
// reference fitted once for all runs, then each law on its plant, its files
// streamed under the output directory.
#pragma once

#include "scenario_file.h"

#include "gsp/simulation.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::app {

// One run: a law on a plant ("paper-decoupled", "paper", "computed-torque").
struct SimulateRun {
  std::string key, label;
  SimulationOptions options;
  SimulationResult result;
  std::vector<std::string> files;  // written under SimulateOptions::out/key
};

// Bad input that only shows once the robots and the motion are known: exit 2.
class RunInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs the scenario and prints its report. Returns 0, or 3 when the motion
// leaves the workspace, a run fails or an output file cannot be written;
// throws RunInputError, RobotFileError and MotionFileError for bad input.
int runSimulate(const SimulateOptions& o);

}  // namespace gsp::app
