// One stage on a fixed base: the task-space model and forward and inverse
// dynamics over a batch, with gsp dynamics' checks and messages.
#include "arrays.h"
#include "dynamics.h"
#include "errors.h"
#include "task_space_arrays.h"
#include "workspace_check.h"

#include "gsp/stage_dynamics.h"

#include <memory>
#include <string>

namespace gsp::python {

namespace {

struct StageInputs {
  StateArray p, pd, Q;
  Batch batch;
};

StageInputs stageInputs(py::handle p, py::handle pd, py::handle Q_plate) {
  StageInputs in{stateArray(p, "p", 6, kMaxPose, "m, rad"),
                 stateArrayOrZeros(pd, "pd", 6, kMaxRate, "m/s, rad/s"),
                 stateArrayOrZeros(Q_plate, "Q_plate", 6, kMaxLegForce, "N, N m/rad"),
                 {}};
  in.batch = commonBatch({&in.p, &in.pd, &in.Q});
  return in;
}

void checkPose(const StageModel& m, const Vector6d& p, long row) {
  if (Status s = checkWorkspaceQuickly(m, p); !s.ok())
    fail(s, "the pose p is outside " + m.robot.name + "'s workspace", row);
}

}  // namespace

py::dict stageTaskSpaceModel(const StageModel& m, py::handle p, py::handle pd, py::handle Q_plate,
                             bool check_workspace) {
  const StageInputs in = stageInputs(p, pd, Q_plate);
  const Batch& b = in.batch;
  TaskSpaceArrays<6> out(b);
  {
    py::gil_scoped_release release;
    auto data = std::make_unique<StageData>();
    for (long r = 0; r < b.rows; ++r) {
      const Vector6d pose = in.p.vec<6>(r);
      if (check_workspace) checkPose(m, pose, b.row(r));
      if (Status s = computeTaskSpaceModel(m, *data, pose, in.pd.vec<6>(r), in.Q.vec<6>(r)); !s.ok())
        fail(s, "the task-space model", b.row(r));
      const TaskSpaceModel& t = data->task;
      out.write(r, t.Jd, t.Mbar, t.Cbar_pd, t.Pbar, t.Qbar);
    }
  }
  return out.dict();
}

py::array_t<double> stageDynamics(const StageModel& m, Direction direction, py::handle p, py::handle pd,
                                  py::handle given, py::handle Q_plate, bool check_workspace) {
  const bool forward = direction == Direction::forward;
  const StageInputs in = stageInputs(p, pd, Q_plate);
  const StateArray G = forward ? stateArray(given, "U", 6, kMaxLegForce, "N")
                               : stateArray(given, "pdd", 6, kMaxAcceleration, "m/s^2, rad/s^2");
  const Batch b = commonBatch({&in.p, &in.pd, &in.Q, &G});
  py::array_t<double> answer = outputArray(b, {6});
  double* o = answer.mutable_data();
  {
    py::gil_scoped_release release;
    auto data = std::make_unique<StageData>();
    Vector6d x;
    for (long r = 0; r < b.rows; ++r) {
      const Vector6d pose = in.p.vec<6>(r);
      if (check_workspace) checkPose(m, pose, b.row(r));
      const Status s = forward ? forwardDynamics(m, *data, pose, in.pd.vec<6>(r), G.vec<6>(r), x, in.Q.vec<6>(r))
                               : inverseDynamics(m, *data, pose, in.pd.vec<6>(r), G.vec<6>(r), x, in.Q.vec<6>(r));
      if (!s.ok()) fail(s, forward ? "forward dynamics" : "inverse dynamics", b.row(r));
      if (!x.allFinite()) throwNotFinite(forward ? "p''" : "U", forward ? "U" : "pdd", b.row(r));
      Eigen::Map<Vector6d>(o + 6 * r) = x;
    }
  }
  return answer;
}

}  // namespace gsp::python
