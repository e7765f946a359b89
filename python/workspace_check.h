// The workspace check of gsp dynamics (gsp::checkWorkspace: the strokes,
// then cond_2(J_d) <= max_condition), with the same decision and the same
// status, but without its 6 x 6 SVD on the common path: the SVD is 5 us of
// a 2 us evaluation, twice per dual-stage state.
#pragma once

#include "gsp/kinematics.h"

namespace gsp::python {

// A pose whose legs are all within their strokes and whose Frobenius bound
// ||J_d||_F ||J_d^-1||_F (never below cond_2) is within the limit passes;
// every other pose goes to checkWorkspace itself, which decides it exactly
// and words its status.
Status checkWorkspaceQuickly(const StageModel& m, const Vector6d& p);

}  // namespace gsp::python
