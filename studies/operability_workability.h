// What a sweep's cases say per sea state and heading: a sea state at a
// heading works when every seed of it does, and the share of time a
// scatter diagram spends in the workable ones. The CLI's table, files and
// figures and gsp.operability's result all count it here.
#pragma once

#include "operability_options.h"
#include "operability_sweep.h"

#include "gsp/scatter_diagram.h"

#include <cstddef>
#include <vector>

namespace gsp::studies {

// The index of a sea state's first seed in `cases` (sweepCases' order).
std::size_t firstSeedIndex(const OperabilityOptions& o, std::size_t heading, std::size_t tp, std::size_t hs);

// The first seed (in case order) of a sea state that is not workable, or
// null when every seed is; `cases` in sweepCases' order for `o`.
const SweepCase* limitingSeed(const OperabilityOptions& o, const std::vector<SweepCase>& cases, std::size_t heading,
                              std::size_t tp, std::size_t hs);

// Workability at each heading of `o` under `scatter`, in heading order.
std::vector<Workability> workabilityByHeading(const OperabilityOptions& o, const ScatterDiagram& scatter,
                                              const std::vector<SweepCase>& cases);

}  // namespace gsp::studies
