// The constant data of one stage: the kernels' parameter array built from a
// robot description, the leg strokes and the limits the runtime enforces.
#pragma once

#include "gsp/robot_description.h"
#include "gsp/types.h"

#include <gsp_kernels.h>

#include <array>

namespace gsp {

namespace layout = gen::layout;

using StageParameters = std::array<double, layout::kParam>;

struct StageModel {
  RobotDescription robot;
  StageParameters param{};  // the kernels' param array (layout in gsp_kernels.h)

  double leg_min = 0, leg_max = 0;  // m
  double leg_damping = 0;           // N s/m
  double force_limit = 0;           // N, infinity when none
  // Each leg's drive reflected on its length (kg, LegActuator::reflectedMass);
  // all zero for ideal legs, and then the model does not read it.
  std::array<double, kLegs> reflected_mass{};
  bool hasReflectedInertia() const;
  // Poses whose J_d condition number (2-norm) exceeds this are refused as too
  // close to a singularity.
  double max_condition = 1e3;
  Vector6d home = Vector6d::Zero();  // level pose at mid-stroke
};

// Throws std::invalid_argument when the home pose cannot be found.
StageModel makeStageModel(const RobotDescription& robot);

// The ten inertial parameters the kernels take for a body given about its
// centre of mass: m, m c, and the tensor about the frame origin, ordered as
// layout::in_* (parallel-axis theorem).
std::array<double, layout::kInertial> inertialParameters(const BodyInertia& b);

// Gravity as the fixed-base kernels see it (in the stage's base frame).
void setBaseGravity(StageParameters& param, const Eigen::Vector3d& g_base);
// Where the stage's base frame sits on the plate below it (moving-base kernels).
void setMount(StageParameters& param, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

}  // namespace gsp
