#include "workspace_check.h"

#include "gsp/core/fast_kernels.h"

#include <Eigen/LU>

namespace gsp::python {

Status checkWorkspaceQuickly(const StageModel& m, const Vector6d& p) {
  Vector6d lengths;
  RowMatrix6d Jd;
  core::taskJacobian(p.data(), m.param.data(), lengths.data(), Jd.data());  // what checkWorkspace computes
  bool within_strokes = true;
  for (int i = 0; i < kLegs; ++i)
    within_strokes = within_strokes && lengths[i] >= m.leg_min && lengths[i] <= m.leg_max;  // NaN fails
  if (within_strokes) {
    const Matrix6d inverse = Eigen::PartialPivLU<Matrix6d>(Jd).inverse();
    if (Jd.norm() * inverse.norm() <= m.max_condition) return Status::success();  // NaN, Inf fail
  }
  return checkWorkspace(m, p);
}

}  // namespace gsp::python
