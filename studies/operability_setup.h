// gsp operability's options as the runtime takes them: each case's setup
// and the grid's cases in order, for the CLI (operability_command.cpp) and
// the Python module (python/operability.cpp) alike.
#pragma once

#include "operability_options.h"
#include "operability_sweep.h"

#include "gsp/dual_stage.h"
#include "gsp/operability.h"

#include <vector>

namespace gsp::studies {

// Each case's setup on `m`: the law and its gains, the limits, the scale,
// the sea's crests; on the deck plate 2 holds deckGoal.
OperabilitySetup operabilitySetup(const OperabilityOptions& o, const DualStageModel& m);

// The grid's cases: heading, then Tp, then Hs, then seed.
std::vector<SweepCase> sweepCases(const OperabilityOptions& o);

}  // namespace gsp::studies
