// Poses p = (x, y, z, alpha, beta, gamma) with R = Rx(alpha) Ry(beta) Rz(gamma)
// (docs/model.md section 3), their rates and accelerations, and the change
// between world and stage-2 (relative to plate 1 and the mount)
// descriptions: the core's types and functions (gsp/core/pose_motion.h)
// under the runtime's names, in double.
#pragma once

#include "gsp/core/pose_motion.h"
#include "gsp/types.h"

namespace gsp {

using Transform = core::Transform<double>;
using PoseMotion = core::PoseMotion<double>;  // a pose with its first and second time derivatives
using FrameMotion = core::FrameMotion<double>;

using core::anglesXYZ;  // the angles of R, beta in [-pi/2, pi/2]
using core::compose;    // a * b
using core::composeMotion;
using core::frameMotion;
using core::inverse;
using core::mountedMotion;  // stage 2's base frame: plate 1's frame composed with the mount
using core::poseMotion;
using core::poseOf;
using core::poseTransform;
using core::poseWithRate;
using core::relativeMotion;
using core::rotationAngle;  // angle (rad) of Ra^T Rb
using core::rotationXYZ;
using core::stillPose;

}  // namespace gsp
