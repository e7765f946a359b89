#include "agreement.h"

#include <memory>

namespace gsp::peer {

Agreement compareForwardDynamics(const DualStageModel& m, MujocoDualStage& mujoco, const Vector12d& p,
                                 const Vector12d& pd, const Vector12d& U) {
  Agreement a;
  auto d = std::make_unique<DualStageData>();
  a.status = coupledForwardDynamics(m, *d, p, pd, U, a.gsp_pdd);
  if (!a.status.ok()) return a;
  a.status = mujoco.setState(p, pd, U);
  if (!a.status.ok()) return a;
  const double scale = a.gsp_pdd.cwiseAbs().maxCoeff();
  mj_forward(mujoco.model(), mujoco.data());
  a.plain_relative = (a.gsp_pdd - mujoco.plateAccelerations()).cwiseAbs().maxCoeff() / scale;
  mujoco.forwardWithVelocityProduct();
  a.mujoco_pdd = mujoco.plateAccelerations();
  a.difference = (a.gsp_pdd - a.mujoco_pdd).cwiseAbs().maxCoeff();
  a.relative = a.difference / scale;
  a.closure = mujoco.closureResidual();
  a.closure_rate = mujoco.closureRateResidual();
  a.solver_iterations = mujoco.data()->solver_iter;
  return a;
}

}  // namespace gsp::peer
