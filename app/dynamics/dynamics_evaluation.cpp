#include "dynamics_evaluation.h"

#include "gsp/kinematics.h"

#include <memory>

namespace gsp::app {

namespace {

void require(const Status& s, const std::string& what) {
  if (!s.ok()) throw WorkspaceError(what + ": " + describe(s));
}

Vector6d legLengths(const StageModel& m, const Vector6d& p) {
  StageKinematics k;
  require(inverseKinematics(m, p, Vector6d::Zero(), k), m.robot.name + " inverse kinematics");
  return k.lengths;
}

}  // namespace

DynamicsResult evaluateStage(const StageModel& m, DynamicsMode mode, const Vector6d& p, const Vector6d& pd,
                             const Vector6d& given) {
  DynamicsResult r;
  auto data = std::make_unique<StageData>();  // large: not on the stack
  require(checkWorkspace(m, p), "the pose p is outside " + m.robot.name + "'s workspace");
  Vector6d answer;
  if (mode == DynamicsMode::kForward)
    require(forwardDynamics(m, *data, p, pd, given, answer), "forward dynamics");
  else
    require(inverseDynamics(m, *data, p, pd, given, answer), "inverse dynamics");
  r.answer = answer;
  r.Jd = data->task.Jd;
  r.Mbar = data->task.Mbar;
  r.legs = legLengths(m, p);
  Vector6d still;
  require(inverseDynamics(m, *data, p, Vector6d::Zero(), Vector6d::Zero(), still), "static forces");
  r.gravity_U = still;
  return r;
}

DynamicsResult evaluateDualStage(const DualStageModel& m, bool coupled, DynamicsMode mode, const Vector12d& p,
                                 const Vector12d& pd, const Vector12d& given) {
  DynamicsResult r;
  auto data = std::make_unique<DualStageData>();  // about 180 kB
  require(checkWorkspace(m.lower, p.head<6>()),
          "p[0..5] (plate 1 in the world) is outside " + m.lower.robot.name + "'s workspace");
  require(checkWorkspace(m.upper, p.tail<6>()),
          "p[6..11] (plate 2 on plate 1) is outside " + m.upper.robot.name + "'s workspace");
  const auto forward = coupled ? coupledForwardDynamics : decoupledForwardDynamics;
  const auto inverse = coupled ? coupledInverseDynamics : decoupledInverseDynamics;
  Vector12d answer;
  if (mode == DynamicsMode::kForward)
    require(forward(m, *data, p, pd, given, answer), "forward dynamics");
  else
    require(inverse(m, *data, p, pd, given, answer), "inverse dynamics");
  r.answer = answer;
  r.Jd = Eigen::MatrixXd::Zero(12, 12);
  r.Jd.topLeftCorner<6, 6>() = data->model.Jd1;
  r.Jd.bottomRightCorner<6, 6>() = data->model.Jd2;
  r.Mbar = data->model.Mbar;
  r.legs.resize(12);
  r.legs << legLengths(m.lower, p.head<6>()), legLengths(m.upper, p.tail<6>());
  Vector12d still;
  require(inverse(m, *data, p, Vector12d::Zero(), Vector12d::Zero(), still), "static forces");
  r.gravity_U = still;
  return r;
}

}  // namespace gsp::app
