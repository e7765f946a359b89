#include "gsp/dual_stage.h"

#include <stdexcept>

namespace gsp {

core::DualStageParameters<double> DualStageModel::view() const {
  core::DualStageParameters<double> v{lower.param.data(), upper.param.data(), mount,   upper.robot.gravity,
                                      lower.leg_damping,  upper.leg_damping,  mounting};
  if (lower.hasReflectedInertia() && mounting == Mounting::lab) v.lower_reflected_mass = lower.reflected_mass.data();
  if (upper.hasReflectedInertia()) v.upper_reflected_mass = upper.reflected_mass.data();
  return v;
}

core::ControllerLimits<double> DualStageModel::limits() const {
  return {{lower.leg_min, lower.leg_max, lower.max_condition}, {upper.leg_min, upper.leg_max, upper.max_condition}};
}

DualStageModel makeDualStageModel(const StageModel& lower, const StageModel& upper, const Transform& mount) {
  if ((lower.robot.gravity - upper.robot.gravity).norm() > 1e-12)
    throw std::invalid_argument("the two robots state different gravity vectors (" + lower.robot.source + ", " +
                                upper.robot.source + ")");
  DualStageModel m{lower, upper, mount};
  setMount(m.upper.param, mount.R, mount.t);
  return m;
}

DualStageModel makeDeckModel(const StageModel& upper, const Transform& mount) {
  DualStageModel m;
  m.upper = upper;
  m.mount = mount;
  m.mounting = Mounting::deck;
  m.lower.robot.name = "deck";
  m.lower.robot.gravity = upper.robot.gravity;
  setMount(m.upper.param, mount.R, mount.t);
  return m;
}

Vector6d deckGoal(const DualStageModel& m) { return poseOf(compose(m.mount, poseTransform(m.upper.home))); }

Vector12d dualHome(const DualStageModel& m, const Vector6d& plate2_world) {
  // plate2_world = pose(p1) * mount * pose(home2): solve for p1, then level it.
  const Transform base = compose(poseTransform(plate2_world), inverse(compose(m.mount, poseTransform(m.upper.home))));
  Vector12d home;
  home << poseOf(base), m.upper.home;
  return home;
}

Status computeCoupledModel(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd) {
  return core::computeCoupledModel(m.view(), d, p, pd);
}

Status computeDecoupledModel(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd) {
  return core::computeDecoupledModel(m.view(), d, p, pd);
}

Status coupledForwardDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                              const Vector12d& U, Vector12d& pdd) {
  return core::coupledForwardDynamics(m.view(), d, p, pd, U, pdd);
}

Status decoupledForwardDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                                const Vector12d& U, Vector12d& pdd) {
  return core::decoupledForwardDynamics(m.view(), d, p, pd, U, pdd);
}

Status coupledInverseDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                              const Vector12d& pdd, Vector12d& U) {
  return core::coupledInverseDynamics(m.view(), d, p, pd, pdd, U);
}

Status decoupledInverseDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                                const Vector12d& pdd, Vector12d& U) {
  return core::decoupledInverseDynamics(m.view(), d, p, pd, pdd, U);
}

Status deckForwardDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                           const Vector6d& p1dd, const Vector12d& U, Vector12d& pdd) {
  return core::deckForwardDynamics(m.view(), d, p, pd, p1dd, U, pdd);
}

Status deckInverseDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                           const Vector12d& pdd, Vector12d& U) {
  return core::deckInverseDynamics(m.view(), d, p, pd, pdd, U);
}

}  // namespace gsp
