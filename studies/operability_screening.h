// An operability case decided in the frequency domain (gsp/sea_screening.h):
// the sweep's stack linearised once, the case's sea through the ship's RAOs,
// each leg's most probable largest excursion and speed over the sea state's
// duration against its room to the margin-reduced stroke and the speed
// limit. Plate 2's tracking, the leg forces and the condition number are
// not screened: a case the screening finds inside its limits is decided by
// its time-domain run unless the sweep screens alone (SweepMethod::screen).
#pragma once

#include "operability_options.h"

#include "gsp/operability.h"
#include "gsp/sea_screening.h"

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace gsp::studies {

// The moments of each (Tp, heading) a sweep screens, computed once:
// thread-safe, and read back bit for bit, so a case's outcome does not
// depend on which thread filled the entry.
class ScreeningMoments {
 public:
  LegMoments at(double tp, double heading_deg, const std::function<LegMoments()>& compute);

 private:
  std::mutex lock_;
  std::map<std::pair<double, double>, LegMoments> moments_;
};

// The stack of the sweep linearised at its home (the robots loaded):
// on the deck about plate 2's goal over the mount, in the lab about the
// default goal, with the sweep's stroke margin.
std::shared_ptr<const LinearLegModel> sweepLinearLegs(const OperabilityOptions& o);

// The screened outcome of a case (method screened): the first limit by
// its use, stroke (as the commanded motion's, `reference`) or leg speed,
// with screened_use, max_stroke_use and max_leg_speed from the MPMs.
// Needs o.linear_legs (loadSweepInputs); throws InvalidShipOption where
// the vessel's table cannot answer the case's sea.
CaseOutcome screenOperabilityCase(const OperabilityOptions& o, const OperabilityCase& c);

// The legs' statistics of a case's sea at the case's scale (lab).
LegScreening screenedLegs(const OperabilityOptions& o, const OperabilityCase& c);

}  // namespace gsp::studies
