// The dual stage in its 12 plate coordinates, coupled or decoupled: the
// task-space model and forward and inverse dynamics over a batch, with gsp
// dynamics' checks and messages.
#include "arrays.h"
#include "dynamics.h"
#include "errors.h"
#include "task_space_arrays.h"
#include "workspace_check.h"

#include "gsp/kinematics.h"

#include <memory>

namespace gsp::python {

namespace {

void checkPoses(const DualStageModel& m, const Vector12d& p, long row) {
  if (Status s = checkWorkspaceQuickly(m.lower, p.head<6>()); !s.ok())
    fail(s, "p[0..5] (plate 1 in the world) is outside " + m.lower.robot.name + "'s workspace", row, 1);
  if (Status s = checkWorkspaceQuickly(m.upper, p.tail<6>()); !s.ok())
    fail(s, "p[6..11] (plate 2 on plate 1) is outside " + m.upper.robot.name + "'s workspace", row, 2);
}

void requireLab(const DualStageModel& m) {
  if (m.mounting == Mounting::deck)
    throw InputError(
        "the dynamics calls take the lab's dual stage; on the deck plate 1's motion is prescribed "
        "(gsp.simulate(mounting='deck'))");
}

}  // namespace

py::dict dualTaskSpaceModel(const DualStageModel& m, bool coupled, py::handle p, py::handle pd, bool check_workspace) {
  requireLab(m);
  const StateArray P = stateArray(p, "p", 12, kMaxPose, "m, rad");
  const StateArray PD = stateArrayOrZeros(pd, "pd", 12, kMaxRate, "m/s, rad/s");
  const Batch b = commonBatch({&P, &PD});
  TaskSpaceArrays<12> out(b);
  {
    py::gil_scoped_release release;
    auto data = std::make_unique<DualStageData>();
    const auto compute = coupled ? computeCoupledModel : computeDecoupledModel;
    Matrix12d J = Matrix12d::Zero();  // block-diagonal: each stage's J_d
    for (long r = 0; r < b.rows; ++r) {
      const Vector12d pose = P.vec<12>(r);
      if (check_workspace) checkPoses(m, pose, b.row(r));
      if (Status s = compute(m, *data, pose, PD.vec<12>(r)); !s.ok()) fail(s, "the task-space model", b.row(r));
      const CoupledModel& c = data->model;
      J.topLeftCorner<6, 6>() = c.Jd1;
      J.bottomRightCorner<6, 6>() = c.Jd2;
      out.write(r, J, c.Mbar, c.Cbar_pd, c.Pbar, c.Qbar);
    }
  }
  return out.dict();
}

py::array_t<double> dualDynamics(const DualStageModel& m, bool coupled, Direction direction, py::handle p,
                                 py::handle pd, py::handle given, bool check_workspace) {
  requireLab(m);
  const bool forward = direction == Direction::forward;
  const StateArray P = stateArray(p, "p", 12, kMaxPose, "m, rad");
  const StateArray PD = stateArrayOrZeros(pd, "pd", 12, kMaxRate, "m/s, rad/s");
  const StateArray G = forward ? stateArray(given, "U", 12, kMaxLegForce, "N")
                               : stateArray(given, "pdd", 12, kMaxAcceleration, "m/s^2, rad/s^2");
  const Batch b = commonBatch({&P, &PD, &G});
  py::array_t<double> answer = outputArray(b, {12});
  double* o = answer.mutable_data();
  {
    py::gil_scoped_release release;
    auto data = std::make_unique<DualStageData>();
    const auto solve = forward ? (coupled ? coupledForwardDynamics : decoupledForwardDynamics)
                               : (coupled ? coupledInverseDynamics : decoupledInverseDynamics);
    Vector12d x;
    for (long r = 0; r < b.rows; ++r) {
      const Vector12d pose = P.vec<12>(r);
      if (check_workspace) checkPoses(m, pose, b.row(r));
      if (Status s = solve(m, *data, pose, PD.vec<12>(r), G.vec<12>(r), x); !s.ok())
        fail(s, forward ? "forward dynamics" : "inverse dynamics", b.row(r));
      if (!x.allFinite()) throwNotFinite(forward ? "p''" : "U", forward ? "U" : "pdd", b.row(r));
      Eigen::Map<Vector12d>(o + 12 * r) = x;
    }
  }
  return answer;
}

}  // namespace gsp::python
