// What produced a run's results, written beside its metrics
// (provenance.json): the gsp release and kernels, the scenario (every key),
// the robots and the recorded motion by content hash, the sea as generated,
// and plate 1's reference (its scales, why they are not 1:1, the motion's
// and the reference's peaks).
#pragma once

#include "scenario_file.h"
#include "simulate_run.h"

#include "gsp/motion_source.h"
#include "gsp/scenario.h"

#include <string>

namespace gsp::app {

// The provenance as JSON text, for the run `run` of the scenario `o`.
// `plant`: the simulated plant where it is not `m` (the controllers'), else null.
std::string provenanceJson(const SimulateOptions& o, const DualStageModel& m, const DualStageModel* plant,
                           const MotionSource& motion, const PlateReference& reference, const SimulateRun& run);

}  // namespace gsp::app
