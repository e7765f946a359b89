// The check paths in all coordinates (docs/model.md sections 5 and 6): the
// KKT systems of paper eq. 26 for one stage (42 x 42) and for the coupled
// dual stage (84 x 84), and the joint reactions of eq. 28-29. They compute
// what the reduced model computes by an independent route, for the tests,
// `gsp dynamics` and the benchmarks; no hot path uses them. Their
// workspaces are large (30 kB and 180 kB): allocate them once.
#pragma once

#include "gsp/dual_stage.h"
#include "gsp/full_coordinates.h"
#include "gsp/kinematics.h"

#include <Eigen/LU>

namespace gsp {

using Matrix42d = Eigen::Matrix<double, 42, 42>;
using Vector42d = Eigen::Matrix<double, 42, 1>;
using Matrix48d = Eigen::Matrix<double, 48, 48>;
using Vector48d = Eigen::Matrix<double, 48, 1>;
using Matrix84d = Eigen::Matrix<double, 84, 84>;
using Vector84d = Eigen::Matrix<double, 84, 1>;

// One stage in its 24 coordinates.
struct StageKktData {
  StageKinematics kin;
  Vector24d X, Xd, Xdd, h, P, Q;
  Matrix24d M;
  Matrix18x24d G;
  Vector18d gamma;
  Matrix42d kkt;
  Vector42d kkt_rhs;
  Eigen::PartialPivLU<Matrix42d> kkt_lu;
  Matrix24d reaction;  // [B G^T] of eq. 29
  Eigen::PartialPivLU<Matrix24d> reaction_lu;
};

// p'' from the 42 x 42 system [M -G^T; G 0] [X''; lambda] = [B U + Q - h - P; gamma]
// in all 24 coordinates; lambda (the joint reactions) when asked for.
Status forwardDynamicsKKT(const StageModel& m, StageKktData& data, const Vector6d& p, const Vector6d& pd,
                          const Vector6d& U, Vector6d& pdd, const Vector6d& Q_plate = Vector6d::Zero(),
                          Vector18d* lambda = nullptr);

// Leg forces and multipliers from the 24 equations M X'' + h + P - Q = B U + G^T lambda.
Status jointReactions(const StageModel& m, StageKktData& data, const Vector6d& p, const Vector6d& pd,
                      const Vector6d& pdd, Vector6d& U, Vector18d& lambda, const Vector6d& Q_plate = Vector6d::Zero());

// The coupled dual stage in its 48 coordinates.
struct DualStageKktData {
  StageKktData lower, upper;
  Matrix48d M;
  Vector48d X, Xd, h, P, rhs;
  Matrix84d kkt;
  Vector84d kkt_rhs;
  Eigen::PartialPivLU<Matrix84d> kkt_lu;
};

// The coupled model's p'' from the 84 x 84 KKT system in all 48 coordinates
// (stage 2 from the explicit base-pose kernels).
Status coupledForwardDynamicsKKT(const DualStageModel& m, DualStageKktData& d, const Vector12d& p, const Vector12d& pd,
                                 const Vector12d& U, Vector12d& pdd);

}  // namespace gsp
