// gsp's dual-stage state in MuJoCo: the model compiled from the MJCF text,
// a state given in gsp's 12 plate coordinates mapped onto MuJoCo's qpos and
// qvel, the leg forces applied, and the plates' accelerations read back in
// gsp's coordinates (docs/model.md sections 3 and 6).
//
// MuJoCo 2.2.2's free joint: qpos = (world position of the body's origin,
// unit quaternion w x y z of its orientation), qvel = (that position's rate,
// angular velocity in the body's own axes); qacc is qvel's rate.
#pragma once

#include "gsp/dual_stage.h"

#include <mujoco/mujoco.h>

#include <array>
#include <string>

namespace gsp::peer {

class MujocoDualStage {
 public:
  // Throws std::runtime_error with MuJoCo's own error text when it refuses the model.
  MujocoDualStage(const DualStageModel& gsp_model, const std::string& mjcf);
  ~MujocoDualStage();
  MujocoDualStage(const MujocoDualStage&) = delete;
  MujocoDualStage& operator=(const MujocoDualStage&) = delete;

  mjModel* model() { return m_; }
  mjData* data() { return d_; }

  // qpos and qvel from (p, p'): the plates by their world motion, the legs'
  // d, theta, psi and rates by gsp's inverse kinematics; qfrc_applied on the
  // slide joints from the leg forces U = (U1, U2). Fails where gsp's inverse
  // kinematics does.
  Status setState(const Vector12d& p, const Vector12d& pd, const Vector12d& U);
  // The plates' state back in gsp's coordinates, from qpos and qvel.
  void plateState(Vector12d& p, Vector12d& pd) const;
  // p'' from qacc (after mj_forward).
  Vector12d plateAccelerations() const;
  // mj_forward with the term MuJoCo's constraint model leaves out: it solves
  // for J q'' = a_ref, not J q'' + J' q' = a_ref, and leaves the drift to its
  // Baumgarte stabilisation. Here J' q' (central differences of J q' along q',
  // step 1e-6 s) is taken off a_ref before the constraint solve, so that
  // MuJoCo's p'' is that of the closed chains at any rates. For the agreement
  // check only; mj_forward itself is what is timed.
  void forwardWithVelocityProduct();
  // Largest |efc_pos| (m) and |efc_vel| (m/s) over the closures (after
  // mj_forward): how well the mapped state closes the loops.
  double closureResidual() const;
  double closureRateResidual() const;

 private:
  struct Joint {
    int qpos = 0, dof = 0;
  };
  Joint joint(const std::string& name) const;
  FrameMotion plateMotion(int stage, bool with_accelerations) const;

  const DualStageModel& gsp_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  mjData* scratch_ = nullptr;  // the shifted states of forwardWithVelocityProduct
  std::array<Joint, 2> plates_;
  std::array<std::array<std::array<Joint, 3>, kLegs>, 2> legs_;  // [stage][leg][d, theta, psi]
};

}  // namespace gsp::peer
