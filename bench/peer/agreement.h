// gsp's coupled forward dynamics against MuJoCo's mj_forward on the same
// state and leg forces: both engines' p'' in gsp's coordinates.
//
// MuJoCo's closures are soft: each one's acceleration is left off by its
// force times the regulariser R = (1 - d) / d times an estimate of the
// constraint space's diagonal, d = 0.9999 at the stiffest (Closures::stiffest),
// so p'' can agree to a few 1e-4 relative and no better (1.5e-4 to 4.2e-4 on the
// test's and the benchmark's states); that is MuJoCo's model, not
// a solver tolerance. MuJoCo also leaves the closures' velocity product
// J' q' out of its constraint model (MujocoDualStage::forwardWithVelocityProduct),
// which moves its p'' by about 1e-2 relative at the benchmark's rates; the
// check puts it back, and reports plain mj_forward's difference beside it.
#pragma once

#include "mujoco_dual_stage.h"

namespace gsp::peer {

// The closures' softness bounds the agreement (see above); a body's mass
// left out or a force's sign turned is far outside it.
constexpr double kAgreementTolerance = 1e-3;

struct Agreement {
  Status status;  // gsp's, or the inverse kinematics' when the state cannot be mapped
  Vector12d gsp_pdd = Vector12d::Zero(), mujoco_pdd = Vector12d::Zero();
  double difference = 0;      // max |gsp - MuJoCo| over the 12 components (m/s^2 and rad/s^2)
  double relative = 0;        // difference / max |gsp p''|
  double plain_relative = 0;  // the same for plain mj_forward (no J' q')
  double closure = 0;         // MuJoCo's largest closure error at the mapped state (m)
  double closure_rate = 0;    // and its rate (m/s)
  int solver_iterations = 0;  // MuJoCo's
  bool agrees() const { return status.ok() && relative <= kAgreementTolerance; }
};

// Sets the state in `mujoco`, runs gsp's coupled forward dynamics and
// MuJoCo's mj_forward, plain and with the closures' J' q'.
Agreement compareForwardDynamics(const DualStageModel& m, MujocoDualStage& mujoco, const Vector12d& p,
                                 const Vector12d& pd, const Vector12d& U);

}  // namespace gsp::peer
