// The stage model in all 24 coordinates X (docs/model.md section 5), as dense
// fixed-size matrices filled from the generated kernels. Used by the KKT
// forward dynamics, the multipliers, and the checks of the reduced model.
#pragma once

#include "gsp/stage_model.h"
#include "gsp/types.h"

namespace gsp {

using Matrix24d = Eigen::Matrix<double, 24, 24>;
using Matrix18x24d = Eigen::Matrix<double, 18, 24>;
using Vector30d = Eigen::Matrix<double, 30, 1>;
using Matrix30d = Eigen::Matrix<double, 30, 30>;

// Fixed base: X = (d, theta, psi, p).
void constraints(const StageParameters& param, const Vector24d& X, Vector18d& f);
void constraintJacobian(const StageParameters& param, const Vector24d& X, Matrix18x24d& G);
void constraintBias(const StageParameters& param, const Vector24d& X, const Vector24d& Xd, Vector18d& gamma);
void massMatrix(const StageParameters& param, const Vector24d& X, Matrix24d& M);
void coriolisMatrix(const StageParameters& param, const Vector24d& X, const Vector24d& Xd, Matrix24d& C);
void coriolisForce(const StageParameters& param, const Vector24d& X, const Vector24d& Xd, Vector24d& h);
void gravityForce(const StageParameters& param, const Vector24d& X, Vector24d& P);
// T (J) and V (J).
void energy(const StageParameters& param, const Vector24d& X, const Vector24d& Xd, double& T, double& V);

// Moving base: x = (base pose in the world, X), absolute velocities, world gravity.
void movingMassMatrix(const StageParameters& param, const Vector30d& x, Matrix30d& M);
void movingCoriolisForce(const StageParameters& param, const Vector30d& x, const Vector30d& xd, Vector30d& h);
void movingGravityForce(const StageParameters& param, const Vector30d& x, Vector30d& P);
void movingEnergy(const StageParameters& param, const Vector30d& x, const Vector30d& xd, double& T, double& V);

}  // namespace gsp
