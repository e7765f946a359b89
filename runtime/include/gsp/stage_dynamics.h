// Dynamics of one stage on a fixed base (docs/model.md section 5): the
// task-space model, forward and inverse dynamics. The check paths in all 24
// coordinates (the KKT system, the joint reactions) are in gsp/kkt_check.h.
//
// Generalized forces on the plate, `Q_plate`, are in plate coordinates: N on
// x, y, z and N m per rad on alpha, beta, gamma (a wrench W = (f, n) at O in
// the base frame gives Q_plate = [f; E(alpha, beta)^T n]). Leg damping comes
// from the model.
#pragma once

#include "gsp/core/small_cholesky.h"
#include "gsp/kinematics.h"

#include <Eigen/LU>

namespace gsp {

// Mbar p'' + Cbar_pd + Pbar = J_d^T U + Qbar.
struct TaskSpaceModel {
  RowMatrix6d Jd = RowMatrix6d::Zero();
  Matrix6d Mbar = Matrix6d::Zero();
  Vector6d Cbar_pd = Vector6d::Zero();
  Vector6d Pbar = Vector6d::Zero();
  Vector6d Qbar = Vector6d::Zero();      // leg damping and Q_plate
  Vector6d leg_bias = Vector6d::Zero();  // d'' - J_d p'' per leg (m/s^2)
};

// The reduced model's workspace (about 1 kB): what its calls read and write.
struct StageData {
  TaskSpaceModel task;
  core::SmallCholesky<6, double> mbar_factor;
  Eigen::PartialPivLU<Matrix6d> jd_lu;
};

Status computeTaskSpaceModel(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd,
                             const Vector6d& Q_plate = Vector6d::Zero());

// p'' from leg forces U through the reduced model.
Status forwardDynamics(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd, const Vector6d& U,
                       Vector6d& pdd, const Vector6d& Q_plate = Vector6d::Zero());

// Leg forces for a plate motion: U = J_d^-T (Mbar p'' + Cbar p' + Pbar - Qbar).
Status inverseDynamics(const StageModel& m, StageData& data, const Vector6d& p, const Vector6d& pd, const Vector6d& pdd,
                       Vector6d& U, const Vector6d& Q_plate = Vector6d::Zero());

}  // namespace gsp
