// gsp operability's options as the runtime takes them: their checks, each
// case's setup and the grid's cases in order. The CLI
// (operability_command.cpp) and the Python module (python/operability.cpp)
// share them.
#pragma once

#include "operability_grid.h"
#include "operability_sweep.h"
#include "option_table.h"

#include "gsp/dual_stage.h"
#include "gsp/operability.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace gsp::studies {

// Every number in its range and the law one of the three, whether a flag,
// the grid file or a Python keyword set it, and nothing the deck has not
// (a decoupled plant, a scale, a lower stage). Throws OptionError.
void checkOperabilityOptions(const OperabilityOptions& o);

// Each case's setup on `m`: the law and its gains, the limits, the scale
// (a number or two, never "auto": OptionError), the sea's crests; on the
// deck plate 2 holds deckGoal.
OperabilitySetup operabilitySetup(const OperabilityOptions& o, const DualStageModel& m);

// The grid's cases: heading, then Tp, then Hs, then seed.
std::vector<SweepCase> sweepCases(const OperabilityOptions& o);

}  // namespace gsp::studies
