// gsp simulate's rendering of the study (studies/simulate_study.h): the
// plan printed, each run's files streamed under the output directory as
// its samples come, the report at the end.
#pragma once

#include "simulate_options.h"

#include "gsp/simulation.h"

#include <string>
#include <vector>

namespace gsp::app {

using studies::SimulateOptions;

// One run as the report and the files see it.
struct SimulateRun {
  std::string key, label;  // "computed-torque", "computed torque, coupled plant"
  SimulationOptions options;
  SimulationResult result;
  std::vector<std::string> files;  // written under SimulateOptions::out/key
};

// Runs the scenario and prints its report. Returns 0, or 3 when the motion
// leaves the workspace, a run fails or an output file cannot be written;
// throws studies::RunInputError, RobotFileError and MotionFileError for bad
// input.
int runSimulate(const SimulateOptions& o);

}  // namespace gsp::app
