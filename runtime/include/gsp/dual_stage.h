// The dual stage (docs/model.md section 6) in the 12 plate coordinates
// p = (p1, p2): p1 the lower plate's pose in the world, p2 the upper plate's
// pose in its base frame (plate 1's frame composed with the mount).
//
// Coupled model (the physics): stage 2's energies use absolute velocities and
// world gravity, so its inertia and weight load plate 1:
//   Mbar(p) p'' + Cbar_pd + Pbar = [J_d1^T U1 ; J_d2^T U2] + Qbar.
// Decoupled model (the paper's eq. 31): each stage on its own still base,
// stage 2 with gravity in its base frame; block-diagonal.
#pragma once

#include "gsp/pose.h"
#include "gsp/stage_dynamics.h"

namespace gsp {

struct DualStageModel {
  StageModel lower, upper;  // upper.param carries the mount and world gravity
  Transform mount;          // stage 2's base frame in plate 1's frame
};

// Throws std::invalid_argument when the robots' gravities differ.
DualStageModel makeDualStageModel(const StageModel& lower, const StageModel& upper,
                                  const Transform& mount = Transform{});

// Plate poses putting plate 2 at `plate2_world` with stage 2 at its home
// (mid-stroke, level in its base) and plate 1 level below it.
Vector12d dualHome(const DualStageModel& m, const Vector6d& plate2_world);

struct CoupledModel {
  RowMatrix6d Jd1 = RowMatrix6d::Zero(), Jd2 = RowMatrix6d::Zero();
  Matrix12d Mbar = Matrix12d::Zero();
  Vector12d Cbar_pd = Vector12d::Zero(), Pbar = Vector12d::Zero(), Qbar = Vector12d::Zero();
};

using Matrix84d = Eigen::Matrix<double, 84, 84>;
using Vector84d = Eigen::Matrix<double, 84, 1>;
using Vector48d = Eigen::Matrix<double, 48, 1>;
using Matrix48d = Eigen::Matrix<double, 48, 48>;

// Workspace: fixed-size, so the hot paths do not touch the heap. About 180 kB
// with the 84 x 84 KKT system; allocate it once.
struct DualStageData {
  CoupledModel model;
  StageParameters upper_param;  // the upper stage's parameters, base gravity updated
  Vector6d twist, twist_bias;   // stage 2's base twist and its bias (base_twist kernel)
  RowMatrix6d A;                // twist = A p1'
  Eigen::Vector3d gravity_base;
  Eigen::LLT<Matrix12d> llt;
  Eigen::PartialPivLU<Matrix6d> lu1, lu2;
  // Full 48 coordinates (the KKT check path).
  StageData lower, upper;
  Matrix48d M;
  Vector48d X, Xd, h, P, rhs;
  Matrix84d kkt;
  Vector84d kkt_rhs;
  Eigen::PartialPivLU<Matrix84d> kkt_lu;
};

Status computeCoupledModel(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd);
Status computeDecoupledModel(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd);

// p'' from the leg forces U = (U1, U2).
Status coupledForwardDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                              const Vector12d& U, Vector12d& pdd);
Status decoupledForwardDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                                const Vector12d& U, Vector12d& pdd);
// U from p''.
Status coupledInverseDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                              const Vector12d& pdd, Vector12d& U);
Status decoupledInverseDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                                const Vector12d& pdd, Vector12d& U);

// The coupled model's p'' from the 84 x 84 KKT system in all 48 coordinates
// (stage 2 from the explicit base-pose kernels): an independent check path.
Status coupledForwardDynamicsKKT(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                                 const Vector12d& U, Vector12d& pdd);

// Solves Mbar p'' = rhs with the last computed model (forward dynamics).
Status solveAccelerations(DualStageData& d, const Vector12d& U, Vector12d& pdd);
// tau -> U = (J_d1^-T tau1, J_d2^-T tau2) with the last computed model.
Status legForces(DualStageData& d, const Vector12d& tau, Vector12d& U);

}  // namespace gsp
