// gsp simulate's options as the runtime takes them: each run's simulation
// options and label, plate 1's reference plan, the checks that need the
// motion, and what a refused reference means. The CLI (simulate_run.cpp)
// and the Python module (python/simulate_runs.cpp) share them.
#pragma once

#include "scenario_file.h"

#include "gsp/motion_source.h"
#include "gsp/simulation.h"
#include "gsp/status.h"

#include <string>

namespace gsp::app {

// Plate 2's world goal (m, rad) from the options' (m, deg).
Vector6d goalPose(const SimulateOptions& o);

// A run's options: the law on its plant ("paper-decoupled", "paper",
// "computed-torque"), its sensors, its goal.
SimulationOptions simulationOptions(const std::string& key, const SimulateOptions& o);

// How the report names the run ("computed torque, coupled plant", ...).
std::string runLabel(const std::string& key, const SimulateOptions& o);

// One plan for every run: the motion and the robots alone set it.
ReferencePlan referencePlan(const SimulateOptions& o, const MotionSource& motion);

// A recorded motion must cover the whole run (RunInputError otherwise).
void checkMotionSpan(const SimulateOptions& o, const MotionSource& motion, const ReferencePlan& plan);

// What a refused reference means, and which option changes it.
std::string workspaceHint(const SimulateOptions& o, const Status& s);

}  // namespace gsp::app
