// gsp simulate's runs without its files and printout, their rows kept for
// NumPy: the steps of app/simulate_run.cpp (the robots and the motion the
// options name, plate 1's reference fitted once for all runs, each law on
// its plant), so that the same options give the same runs, bit for bit
// (python/tests/test_simulate.py compares them with the CLI's files).
#pragma once

#include "scenario_file.h"

#include "gsp/scenario.h"
#include "gsp/simulation.h"

#include <string>
#include <vector>

namespace gsp::python {

struct KeptRun {
  std::string key, label;  // "computed-torque", "computed torque, coupled plant"
  SimulationOptions options;
  SimulationResult result;
  std::vector<SimulationSample> rows;
};

struct KeptSimulation {
  app::SimulateOptions options;  // as run (on the deck the goal filled in)
  bool on_deck = false;
  std::string motion;                 // the motion in words
  std::string reference_description;  // the motion's peaks, plate 1's scale and why
  PlateReference reference;           // samples cleared
  std::vector<KeptRun> runs;
  // What the CLI writes as "warning: ...": the robots', and the run's (force
  // limits that are not set, a deck motion beyond the strokes).
  std::vector<std::string> robot_warnings, warnings;
};

// Throws app::RunInputError, RobotFileError and MotionFileError for bad
// input, WorkspaceFailure when the reference at a set scale leaves the
// workspace (the CLI's exit 3), as gsp simulate does. Runs without the GIL
// and takes it a hundred times a run to see Ctrl-C.
KeptSimulation runSimulation(const app::SimulateOptions& options);

}  // namespace gsp::python
