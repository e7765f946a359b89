// One operability case as a `gsp simulate` scenario: the sweep's options
// and the case's sea (Hs, Tp, heading, seed) give simulate's options, which
// runScenario runs while an OperabilityMonitor checks every control tick
// against the limits and ends the case at the first one reached. The
// sweep's cases in their order.
#pragma once

#include "operability_options.h"
#include "operability_sweep.h"
#include "simulate_options.h"

#include "gsp/operability.h"

#include <string>
#include <vector>

namespace gsp::studies {

// The case's scenario: one run of the sweep's law, on the sweep's robots,
// every tick an output row (each one is checked), the controllers fed what
// the sweep says (gsp simulate's default sensors, or the exact state).
SimulateOptions operabilityScenario(const OperabilityOptions& o, const OperabilityCase& c);

// Runs one case: its outcome (the first limit reached, or workable) and
// metrics. A reference the plan refuses is the `reference` limit, a run
// that fails its status' limit. Throws std::invalid_argument for a sea out
// of range and RobotFileError for a robot that cannot be loaded.
CaseOutcome runOperabilityCase(const OperabilityOptions& o, const OperabilityCase& c);

// The robots and the vessel of the sweep loaded once (into o.robots and
// o.vessel_raos, so that no case reads a file) and a robot file's findings
// in `warnings`. Throws RobotFileError, VesselFileError.
void loadSweepInputs(OperabilityOptions& o, std::vector<std::string>& warnings);

// The grid's cases: heading, then Tp, then Hs, then seed.
std::vector<SweepCase> sweepCases(const OperabilityOptions& o);

}  // namespace gsp::studies
