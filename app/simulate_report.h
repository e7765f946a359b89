// What gsp simulate prints: the plan before the runs, each run's problems
// (stderr), and the metrics beside the paper's published figures.
#pragma once

#include "scenario_file.h"
#include "simulate_run.h"

#include "gsp/scenario.h"

#include <string>
#include <vector>

namespace gsp::app {

// With --force-limits, a warning for each stage whose robot file sets no limit.
void warnMissingForceLimits(const SimulateOptions& o, const DualStageModel& m);

// The motion, the robots, the goal, the rates and the reference.
void printPlan(const SimulateOptions& o, const DualStageModel& m, const std::string& motion_description,
               const ReferencePlan& plan, const PlateReference& reference);

// What the controllers are fed: the exact state or the sensors and the estimator.
std::string describeMeasurement(const SimulateOptions& o);

// The motion's peaks and plate 1's reference scale, and why it is not 1:1.
std::string describeReference(const SimulateOptions& o, const PlateReference& reference);

// "workable", or "not workable: <the first limit reached> at t = <s>".
std::string runOutcome(const SimulationResult& r);

// A run that reached a limit, saturated force commands (the count and the first recorded
// row at a limit) and refused measurements, on stderr.
void reportRunProblems(const SimulateRun& r);

// Whether `o` is the paper's scenario (its robots, sea, seed, duration and
// goal), the only one whose published figures are printed beside the runs.
bool isPapersScenario(const SimulateOptions& o);

// The metrics of every run, under the paper's for its scenario
// (docs/model.md section 8), and the compensation rates.
// On the deck there is no stage 1 to report.
void printResults(const std::vector<SimulateRun>& runs, const DualStageModel& m, bool paper_scenario);

// The files written (the scenario as run, then each run's) and the wall time.
void printFiles(const std::string& scenario_file, const std::vector<SimulateRun>& runs, double duration,
                double wall_seconds);

}  // namespace gsp::app
