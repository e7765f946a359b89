// The shipped robots as the tests and the benchmarks use them: built once,
// from the robot files compiled into the runtime, with ideal legs (the
// paper's) unless named driven.
#pragma once

#include "gsp/dual_stage.h"

namespace gsp::fixtures {

const StageModel& e1500();
const StageModel& m600();
// The E1500 carrying the M600 on the default mount.
const DualStageModel& dual();
// The same with the shipped robots' assumed leg drives ([actuator] tables).
const DualStageModel& drivenDual();

}  // namespace gsp::fixtures
