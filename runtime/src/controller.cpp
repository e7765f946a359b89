#include "gsp/controller.h"

#include "gsp/kinematics.h"

#include <array>
#include <cmath>

namespace gsp {

Status initController(const DualStageModel& m, ControllerData& data, const Vector12d& p_hold) {
  return core::initController(m.view(), data, p_hold);
}

void integrateErrors(const DualStageModel& m, const ControllerGains& g, ControllerData& data, const PoseMotion& ref1,
                     double dt) {
  if (m.mounting == Mounting::lab) data.integral.head<6>() += (g.ki1 * dt) * (ref1.p - data.p.head<6>());
  data.integral.tail<6>() += (g.ki2 * dt) * (data.goal2.p - data.p.tail<6>());
}

Status preloadIntegral(const DualStageModel& m, ControllerData& data, const Vector12d& p_hold) {
  // The paper's law at rest with no error gives T = Pbar of each stage on
  // its own (stage 2's gravity in its base frame): the hold's task forces
  // J_d^T U less that.
  const core::DualStageParameters<double> v = m.view();
  const FrameMotion base =
      core::detail::upperBaseMotion<double>(v, p_hold.head<6>(), Vector6d::Zero(), Vector6d::Zero());
  std::array<double, layout::kParam> upper = m.upper.param;
  core::setBaseGravity<double>(upper.data(), base.T.R.transpose() * v.gravity);
  data.integral.setZero();
  for (int stage = 0; stage < 2; ++stage) {
    if (stage == 0 && m.mounting == Mounting::deck) continue;
    const double* param = stage == 0 ? m.lower.param.data() : upper.data();
    RowMatrix6d Jd;
    Vector6d gravity;
    const Vector6d p = p_hold.segment<6>(6 * stage);
    core::taskGravity(p.data(), param, Jd.data(), gravity.data());
    const Vector6d task = Jd.transpose() * data.last_output.segment<6>(6 * stage) - gravity;
    if (!task.allFinite()) return Status::failure(StatusCode::not_finite).atStage(stage + 1);
    data.integral.segment<6>(6 * stage) = task;
  }
  return Status::success();
}

void measuredPlateState(const DualStageModel& m, const PlateMeasurement& meas, Vector12d& p, Vector12d& pd) {
  core::measuredPlateState(m.view(), meas, p, pd);
}

namespace {

// The core's figure for a near singularity is the bound that decided; a
// refused tick can afford the exact 2-norm condition number (an SVD), so
// the message reads as the planner's.
Status withExactCondition(const DualStageModel& m, const ControllerData& data, Status s) {
  if (s.code != StatusCode::near_singularity) return s;
  const StageModel& stage = s.stage == 1 ? m.lower : m.upper;
  Vector6d lengths;
  RowMatrix6d Jd;
  gen::task_jacobian(data.p.segment<6>(s.stage == 1 ? 0 : 6).eval().data(), stage.param.data(), lengths.data(),
                     Jd.data());
  const double exact = conditionNumber(Jd);
  if (std::isfinite(exact)) s.value = exact;
  return s;
}

}  // namespace

Status controllerStep(const DualStageModel& m, ControlLaw law, const ControllerGains& g, ControllerData& data,
                      const PlateMeasurement& meas, const PoseMotion& ref1, const Vector6d& goal2, Vector12d& U) {
  return withExactCondition(m, data, core::controllerStep(m.view(), m.limits(), law, g, data, meas, ref1, goal2, U));
}

Status controllerStep(const DualStageModel& m, ControlLaw law, const ControllerGains& g, ControllerData& data,
                      const PlateState& state, const PoseMotion& ref1, const Vector6d& goal2, Vector12d& U) {
  return withExactCondition(m, data, core::controllerStep(m.view(), m.limits(), law, g, data, state, ref1, goal2, U));
}

}  // namespace gsp
