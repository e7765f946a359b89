#include "gsp/controller.h"

#include "gsp/kinematics.h"

#include <cmath>

namespace gsp {

Status initController(const DualStageModel& m, ControllerData& data, const Vector12d& p_hold) {
  return core::initController(m.view(), data, p_hold);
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
