// Kinematics of one stage (docs/model.md section 3; paper eq. 9 and 12): the
// closed-form inverse kinematics with its rates and accelerations, the
// workspace checks, and forward kinematics from measured leg lengths.
#pragma once

#include "gsp/stage_model.h"
#include "gsp/status.h"
#include "gsp/types.h"

namespace gsp {

using Matrix18x6d = Eigen::Matrix<double, 18, 6, Eigen::RowMajor>;

struct StageKinematics {
  Vector6d lengths = Vector6d::Zero();   // d (m)
  Vector18d q = Vector18d::Zero();       // d, theta, psi, in X order
  Vector18d qd = Vector18d::Zero();      // q' = H p'
  Vector18d s = Vector18d::Zero();       // q'' = H p'' + s
  Matrix18x6d H = Matrix18x6d::Zero();   // dq/dp
  RowMatrix6d Jd = RowMatrix6d::Zero();  // dd/dp, the rows of H for d
};

// Closed form; not_finite on NaN/Inf input, unreachable when a leg's axis
// cannot be described by (theta, psi) (a horizontal leg, or zero length).
// The leg strokes are not checked here (see checkLegStrokes).
Status inverseKinematics(const StageModel& m, const Vector6d& p, const Vector6d& pd, StageKinematics& k);

// q'' = H p'' + s.
void jointAccelerations(const StageKinematics& k, const Vector6d& pdd, Vector18d& qdd);

// The 24 coordinates X = (q, p) and rates X' = (q', p').
void fullCoordinates(const StageKinematics& k, const Vector6d& p, const Vector6d& pd, Vector24d& X, Vector24d& Xd);

// leg_too_short / leg_too_long naming the first leg outside [leg_min, leg_max].
Status checkLegStrokes(const StageModel& m, const Vector6d& lengths);
// 2-norm condition number sigma_max / sigma_min (infinity when singular).
double conditionNumber(const RowMatrix6d& Jd);
// near_singularity when cond(J_d) > m.max_condition.
Status checkSingularity(const StageModel& m, const RowMatrix6d& Jd);
// Strokes and singularity at a pose.
Status checkWorkspace(const StageModel& m, const Vector6d& p);

struct ForwardKinematicsOptions {
  int max_iterations = 30;
  double tolerance = 1e-13;  // on the largest leg-length residual (m)
};

struct ForwardKinematicsResult {
  Vector6d p = Vector6d::Zero();
  int iterations = 0;
  double residual = 0;  // largest |d_i(p) - d_i| (m)
};

// Newton on the loop equations with theta and psi eliminated: d(p) = lengths,
// from `seed` (the home pose or the last solution). no_convergence reports
// the residual; lengths outside the strokes are refused first.
Status forwardKinematics(const StageModel& m, const Vector6d& lengths, const Vector6d& seed,
                         ForwardKinematicsResult& result, const ForwardKinematicsOptions& options = {});

}  // namespace gsp
