// A `gsp simulate` scenario in words and as the runtime plans it: each
// run's label, plate 1's reference plan, the checks that need the motion,
// what a refused reference means, and the lines that describe the motion
// reference and the measurement. Every front end says the same.
#pragma once

#include "simulate_options.h"

#include "gsp/motion_source.h"
#include "gsp/scenario.h"
#include "gsp/simulation.h"
#include "gsp/status.h"

#include <stdexcept>
#include <string>

namespace gsp::studies {

// Bad input that only shows once the robots and the motion are known: exit 2.
class RunInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How the report names the run ("computed torque, coupled plant", ...).
std::string runLabel(RunKind run, const SimulateOptions& o);

// What the controllers are fed: the exact state or the sensors and the estimator.
std::string describeMeasurement(const SimulateOptions& o);

// "integral action: ..." with each law's K_I, or empty when there is none.
std::string describeIntegralAction(const SimulateOptions& o);

// The motion's peaks and plate 1's reference scale, and what set it: the
// sea state's statistics (plan.scale_cap_source), or the limit the run's
// samples reach just above it, and when.
std::string describeReference(const SimulateOptions& o, const ReferencePlan& plan, const PlateReference& reference);

// "workable", or "not workable: <the first limit reached> at t = <s>".
std::string runOutcome(const SimulationResult& r);

// Whether `o` is the paper's scenario (its robots, sea, seed, duration and
// goal), the only one whose published figures are printed beside the runs.
bool isPapersScenario(const SimulateOptions& o);

// One plan for every run: the motion and the robots alone set it.
ReferencePlan referencePlan(const SimulateOptions& o, const MotionSource& motion);

// In the lab with both scales fitted and a generated sea: the plan's
// scale capped at the sea state's own (gsp/sea_screening.h): the largest
// at which every leg's most probable largest excursion over o.sea_duration
// fits its margin-reduced room, so every run of the sea state shares it;
// the run's samples may lower it still. Nothing for sea_duration 0.
void capBySeaState(const SimulateOptions& o, const DualStageModel& m, const MotionSource& motion, ReferencePlan& plan);

// A recorded motion must cover the whole run (RunInputError otherwise).
void checkMotionSpan(const SimulateOptions& o, const MotionSource& motion, const ReferencePlan& plan);

// What a refused reference means, and which option changes it.
std::string workspaceHint(const SimulateOptions& o, const Status& s);

}  // namespace gsp::studies
