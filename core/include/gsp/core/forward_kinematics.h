// Forward kinematics on the scalar type (docs/model.md section 3): a plate's
// pose from its six measured leg lengths, Newton on d(p) = lengths with the
// task Jacobian J_d = dd/dp from the generated task_jacobian kernel and the
// lengths |t + R a_i - b_i| (legLengths). The one
// implementation behind the runtime's gsp::forwardKinematics (double) and
// the firmware's encoder-input step (double, float). A warm start from the
// last tick converges in two or three steps at a 1 kHz tick; the number of
// steps is bounded by the caller, so a step's time is too.
#pragma once

#include "gsp/core/lu_solve.h"
#include "gsp/core/types.h"
#include "gsp/core/workspace_checks.h"

#include <gsp_kernels.h>

#include <Eigen/LU>

#include <cmath>

namespace gsp::core {

template <typename real>
struct KinematicsResult {
  int iterations = 0;  // Newton steps taken
  real residual = 0;   // largest |d_i(p) - lengths_i| at the returned p (m)
};

// Newton from the seed in `p` to a residual of at most `tolerance` (m) in at
// most `max_iterations` steps, and at least `min_iterations`: a tracking
// caller's seed (a prediction) may already be within a tolerance as loose
// as float's, and a step that takes it unchanged would hand the prediction
// back as a measurement. `p` is left at the last iterate. Fails with
// unreachable (a pose the kernel cannot take: NaN lengths or J_d),
// singular_matrix (J_d singular on the way) or no_convergence (value: the
// residual, limit: the tolerance). The strokes are not checked here
// (checkLegLengths).
template <typename real>
GSP_NOINLINE Status<real> forwardKinematics(const real* param, const Vec6<real>& lengths, int max_iterations,
                                            real tolerance, Vec6<real>& p, KinematicsResult<real>& result,
                                            int min_iterations = 0) {
  RowMat6<real> Jd;
  Vec6<real> d, unused;
  for (result.iterations = 0; result.iterations <= max_iterations; ++result.iterations) {
    // The residual from the legs' lengths alone (six norms) where it may
    // end the search; the Jacobian kernel, which gives the lengths too, where
    // a step is taken anyway.
    const bool step_due = result.iterations < min_iterations;
    if (step_due)
      gen::task_jacobian<real>(p.data(), param, d.data(), Jd.data());
    else
      legLengths(param, p, d);
    if (!d.allFinite()) return Status<real>::failure(StatusCode::unreachable);
    d -= lengths;
    result.residual = d.cwiseAbs().maxCoeff();
    if (!step_due && result.residual <= tolerance) return Status<real>::success();
    if (result.iterations == max_iterations) break;
    if (!step_due) gen::task_jacobian<real>(p.data(), param, unused.data(), Jd.data());
    if (!Jd.allFinite()) return Status<real>::failure(StatusCode::unreachable);
    const Eigen::PartialPivLU<Mat6<real>> lu(Jd);
    if (!(std::abs(lu.determinant()) > 0)) return Status<real>::failure(StatusCode::singular_matrix);
    p -= luSolve(lu, d);
  }
  return Status<real>::failure(StatusCode::no_convergence, -1, result.residual, tolerance);
}

// Measured leg lengths against a stage's stroke: the first leg not finite
// (not_finite) or outside it, with its length and the limit.
template <typename real>
Status<real> checkLegLengths(const real* lengths, const StageLimits<real>& lim, int stage) {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(lengths[i])) return Status<real>::failure(StatusCode::not_finite, i).atStage(stage);
    if (lengths[i] < lim.leg_min)
      return Status<real>::failure(StatusCode::leg_too_short, i, lengths[i], lim.leg_min).atStage(stage);
    if (lengths[i] > lim.leg_max)
      return Status<real>::failure(StatusCode::leg_too_long, i, lengths[i], lim.leg_max).atStage(stage);
  }
  return Status<real>::success();
}

// The variance each plate coordinate inherits from encoders of variance
// `sigma2` (m^2) at pose p: sigma2 diag((J_d^T J_d)^-1) = sigma2 times the
// squared norms of J_d^-1's rows, which are J_d^-T's columns. False when
// J_d is singular or not finite at p.
template <typename real>
bool encoderPoseVariance(const real* param, const Vec6<real>& p, real sigma2, Vec6<real>& variance) {
  RowMat6<real> Jd;
  Vec6<real> d;
  gen::task_jacobian<real>(p.data(), param, d.data(), Jd.data());
  if (!Jd.allFinite()) return false;
  const Eigen::PartialPivLU<Mat6<real>> lu(Jd.transpose());
  if (!(std::abs(lu.determinant()) > 0)) return false;
  for (int j = 0; j < 6; ++j)
    variance[j] = sigma2 * luSolve<real>(lu, Vec6<real>::Unit(j)).squaredNorm();
  return variance.allFinite();
}

}  // namespace gsp::core
