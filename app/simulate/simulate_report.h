// What gsp simulate prints: the plan before the runs, each run's problems
// (stderr), and the metrics beside the paper's published figures.
#pragma once

#include "simulate_description.h"
#include "simulate_run.h"

#include "gsp/scenario.h"

#include <string>
#include <vector>

namespace gsp::app {

// The motion, the robots, the goal, the rates and the reference.
void printPlan(const SimulateOptions& o, const DualStageModel& m, const std::string& motion_description,
               const ReferencePlan& plan, const PlateReference& reference);

// A run that reached a limit, saturated force commands (the count and the first recorded
// row at a limit) and refused measurements, on stderr.
void reportRunProblems(const SimulateRun& r);

// The metrics of every run, under the paper's for its scenario
// (docs/model.md section 8), and the compensation rates.
// On the deck there is no stage 1 to report.
// No compensation rates when plate 2 follows a motion (--upper-motion).
void printResults(const std::vector<SimulateRun>& runs, const DualStageModel& m, bool paper_scenario,
                  bool plate2_follows_motion);

// The files written (the scenario as run, each run's, the manifest) and the wall time.
void printFiles(const std::vector<std::string>& files, size_t run_count, double duration, double wall_seconds);

}  // namespace gsp::app
