// Poses p = (x, y, z, alpha, beta, gamma) with R = Rx(alpha) Ry(beta) Rz(gamma)
// (docs/model.md section 3), their rates and accelerations, and the change between
// world and stage-2 (relative to plate 1 and the mount) descriptions.
#pragma once

#include "gsp/types.h"

#include <Eigen/Core>

namespace gsp {

struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

Eigen::Matrix3d rotationXYZ(const Eigen::Vector3d& angles);
// The angles of R, beta in [-pi/2, pi/2].
Eigen::Vector3d anglesXYZ(const Eigen::Matrix3d& R);
Transform poseTransform(const Vector6d& p);
Vector6d poseOf(const Transform& T);
Transform compose(const Transform& a, const Transform& b);  // a * b
Transform inverse(const Transform& T);
// Angle (rad) of the rotation Ra^T Rb.
double rotationAngle(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb);

// A pose with its first and second time derivatives.
struct PoseMotion {
  Vector6d p = Vector6d::Zero(), pd = Vector6d::Zero(), pdd = Vector6d::Zero();
};

// Builders that zero what they are not given (a braced {} would leave an
// Eigen vector uninitialised).
PoseMotion stillPose(const Vector6d& p);
PoseMotion poseWithRate(const Vector6d& p, const Vector6d& pd);

// A frame's motion as rigid-body quantities, all in the reference frame's
// axes: orientation and origin, angular velocity w, origin velocity v, and
// their derivatives.
struct FrameMotion {
  Transform T;
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_dot = Eigen::Vector3d::Zero(), v_dot = Eigen::Vector3d::Zero();
};

FrameMotion frameMotion(const PoseMotion& m);
PoseMotion poseMotion(const FrameMotion& f);

// The frame `local` (given relative to the moving frame `parent`) seen from
// the reference frame of `parent`.
FrameMotion composeMotion(const FrameMotion& parent, const FrameMotion& local);
// The frame `absolute` described relative to the moving frame `parent`.
FrameMotion relativeMotion(const FrameMotion& parent, const FrameMotion& absolute);

// Stage 2's base frame (plate 1's frame composed with the constant mount).
FrameMotion mountedMotion(const FrameMotion& plate1, const Transform& mount);

}  // namespace gsp
