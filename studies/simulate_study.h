// The `gsp simulate` study as one library call: the robots and the motion
// the options name, plate 1's reference planned once for all runs, then each
// run (a law on its plant) with its samples streamed to an observer. The
// CLI, the Python module and the sensitivity study call it and only render
// what it reports.
#pragma once

#include "simulate_description.h"
#include "simulate_options.h"

#include "gsp/dual_stage.h"
#include "gsp/motion_source.h"
#include "gsp/scenario.h"
#include "gsp/simulation.h"
#include "gsp/status.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::studies {

// One run: a law on a plant.
struct ScenarioRun {
  RunKind run = RunKind::paper;
  std::string label;  // "computed torque, coupled plant"
  SimulationOptions options;
  SimulationResult result;
};

// The scenario as planned: what every run shares.
struct ScenarioPlan {
  SimulateOptions options;  // as run: on the deck a goal not given is filled in over the mount
  DualStageModel model;     // the controllers' (and the reference's) model
  // The simulated plant where it is not `model` (--plant-lower, --plant-upper): null when it is.
  std::shared_ptr<const DualStageModel> plant;
  std::unique_ptr<MotionSource> motion;
  std::string motion_description;
  // Plate 2's motion on plate 1 (--upper-motion): null when it holds its world goal.
  std::unique_ptr<MotionSource> upper_motion;
  ReferencePlan plan;
  PlateReference reference;  // its samples are held only for a short run
};

// In the lab, a reference at a set scale that leaves the workspace (the
// CLI's exit 3); the status says where.
class WorkspaceError : public std::runtime_error {
 public:
  WorkspaceError(const std::string& message, const Status& status) : std::runtime_error(message), status_(status) {}
  const Status& status() const { return status_; }

 private:
  Status status_;
};

// What a front end sees of a scenario as it runs; every call has a default
// that does nothing. A call may throw to stop the scenario (an output that
// cannot be written, Ctrl-C): the exception leaves runScenario.
class ScenarioObserver {
 public:
  virtual ~ScenarioObserver() = default;
  // A robot file's finding (`robot`) or the run's (force limits that are
  // not set, a deck motion beyond the strokes), as it arises.
  virtual void warning(const std::string& /*text*/, bool /*robot*/) {}
  // Called every few thousand samples while the reference is planned.
  virtual void planning() {}
  // The reference refused at `failure_time` (s), before runScenario says
  // so its own way (an error in the lab, a warning on the deck); a study
  // whose case ends there throws.
  virtual void referenceRefused(const ScenarioPlan& /*plan*/, const Status& /*status*/, double /*failure_time*/) {}
  virtual void planned(const ScenarioPlan& /*plan*/) {}
  virtual void runStarts(const ScenarioRun& /*run*/) {}
  virtual void sample(const ScenarioRun& /*run*/, const SimulationSample& /*row*/) {}
  virtual void progress(const ScenarioRun& /*run*/, double /*fraction*/) {}
  virtual void runEnds(const ScenarioRun& /*run*/) {}
};

// Runs the scenario. Throws RunInputError, RobotFileError and
// MotionFileError for bad input, WorkspaceError as said above, and what
// the observer throws. Returns the plan (the reference's samples cleared)
// and the runs, in the options' order.
struct ScenarioOutcome {
  ScenarioPlan plan;
  std::vector<ScenarioRun> runs;
};
ScenarioOutcome runScenario(const SimulateOptions& options, ScenarioObserver& observer);

}  // namespace gsp::studies
