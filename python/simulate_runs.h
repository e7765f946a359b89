// gsp.simulate's study: studies::runScenario with its rows kept for NumPy
// and its warnings kept for Python's warnings, Ctrl-C seen while it plans
// and runs.
#pragma once

#include "simulate_study.h"

#include <string>
#include <vector>

namespace gsp::python {

struct KeptSimulation {
  studies::ScenarioOutcome outcome;
  std::vector<std::vector<SimulationSample>> rows;  // per run, in the outcome's order
  // What the CLI writes as "warning: ...": the robots', and the run's.
  std::vector<std::string> robot_warnings, warnings;
};

// Throws what runScenario throws (and KeyboardInterrupt's error_already_set).
// Runs without the GIL and takes it now and then to see Ctrl-C.
KeptSimulation runSimulation(const studies::SimulateOptions& options);

}  // namespace gsp::python
