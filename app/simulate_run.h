// gsp simulate's rendering of the study (studies/simulate_study.h): the
// plan printed, each run's files streamed under the output directory as
// its samples come, the report at the end.
#pragma once

#include "simulate_options.h"
#include "simulate_study.h"

#include "gsp/simulation.h"

#include <string>
#include <vector>

namespace gsp::app {

using studies::SimulateOptions;

// One run of the study and the files it wrote, under SimulateOptions::out/<its runKey>.
struct SimulateRun : studies::ScenarioRun {
  std::vector<std::string> files;
};

// Runs the scenario and prints its report. Returns 0, or 3 when the motion
// leaves the workspace, a run fails or an output file cannot be written;
// throws studies::RunInputError, RobotFileError and MotionFileError for bad
// input.
int runSimulate(const SimulateOptions& o);

}  // namespace gsp::app
