// Dynamics of one stage on a fixed base (docs/model.md section 5): the task-space
// model, forward dynamics two ways (reduced, and the KKT system of paper eq.
// 26), inverse dynamics, and the joint reactions (multipliers, eq. 28-29).
//
// Generalized forces on the plate, `Q_plate`, are in plate coordinates: N on
// x, y, z and N m per rad on alpha, beta, gamma (a wrench W = (f, n) at O in
// the base frame gives Q_plate = [f; E(alpha, beta)^T n]). Leg damping comes
// from the model.
#pragma once

#include "gsp/full_coordinates.h"
#include "gsp/kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace gsp {

// Mbar p'' + Cbar_pd + Pbar = J_d^T U + Qbar.
struct TaskSpaceModel {
  RowMatrix6d Jd = RowMatrix6d::Zero();
  Matrix6d Mbar = Matrix6d::Zero();
  Vector6d Cbar_pd = Vector6d::Zero();
  Vector6d Pbar = Vector6d::Zero();
  Vector6d Qbar = Vector6d::Zero();  // leg damping and Q_plate
};

using Matrix42d = Eigen::Matrix<double, 42, 42>;
using Vector42d = Eigen::Matrix<double, 42, 1>;

// Workspace of the dynamics calls: every member is fixed-size, so nothing
// here touches the heap.
struct StageData {
  TaskSpaceModel task;
  StageKinematics kin;
  Eigen::LLT<Matrix6d> mbar_llt;
  Eigen::PartialPivLU<Matrix6d> jd_lu;
  // Full coordinates.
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

Status computeTaskSpaceModel(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                             const Vector6d& Q_plate = Vector6d::Zero());

// p'' from leg forces U through the reduced model.
Status forwardDynamics(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                       const Vector6d& U, Vector6d& pdd, const Vector6d& Q_plate = Vector6d::Zero());

// p'' from the 42 x 42 system [M -G^T; G 0] [X''; lambda] = [B U + Q - h - P; gamma]
// in all 24 coordinates; lambda (the joint reactions) when asked for.
Status forwardDynamicsKKT(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                          const Vector6d& U, Vector6d& pdd, const Vector6d& Q_plate = Vector6d::Zero(),
                          Vector18d* lambda = nullptr);

// Leg forces for a plate motion: U = J_d^-T (Mbar p'' + Cbar p' + Pbar - Qbar).
Status inverseDynamics(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                       const Vector6d& pdd, Vector6d& U, const Vector6d& Q_plate = Vector6d::Zero());

// Leg forces and multipliers from the 24 equations M X'' + h + P - Q = B U + G^T lambda.
Status jointReactions(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                      const Vector6d& pdd, Vector6d& U, Vector18d& lambda,
                      const Vector6d& Q_plate = Vector6d::Zero());

}  // namespace gsp
