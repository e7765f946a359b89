// What the controller checks on a measured pose before it trusts it: the leg
// strokes (every tick, from the joint positions in the parameter array) and
// the J_d condition number (2-norm, as gsp::conditionNumber and the
// planner), decided from guaranteed bounds rather than an SVD, so a
// bare-metal build needs no iterative eigen solver and a well-conditioned
// pose costs one 6 x 6 inverse.
#pragma once

#include "gsp/core/pose_motion.h"
#include "gsp/core/types.h"

#include <gsp_kernels.h>

#include <cmath>
#include <limits>

namespace gsp::core {

// One stage's limits. The defaults check nothing.
template <typename real>
struct StageLimits {
  real leg_min = -std::numeric_limits<real>::infinity();       // m
  real leg_max = std::numeric_limits<real>::infinity();        // m
  real max_condition = std::numeric_limits<real>::infinity();  // cond_2(J_d) above this is refused
  real force_limit = std::numeric_limits<real>::infinity();    // N, |U| per leg above this is refused
};

template <typename real>
struct ControllerLimits {
  StageLimits<real> lower, upper;
};

// A stage's commanded leg forces against its force limit: the first leg
// beyond it, by magnitude (NaN counts as beyond).
template <typename real>
Status<real> checkLegForces(const real* U, const StageLimits<real>& lim, int stage) {
  if (lim.force_limit == std::numeric_limits<real>::infinity()) return Status<real>::success();
  for (int i = 0; i < 6; ++i)
    if (!(std::abs(U[i]) <= lim.force_limit))
      return Status<real>::failure(StatusCode::force_limit, i, U[i], lim.force_limit).atStage(stage);
  return Status<real>::success();
}

// Leg lengths |t + R a_i - b_i| of a stage with its plate at T (in its base
// frame): 6 norms, far cheaper than a kinematics kernel.
template <typename real>
void legLengths(const real* param, const Transform<real>& T, Vec6<real>& d) {
  namespace L = gen::layout;
  for (int i = 0; i < L::kLegs; ++i) {
    const real* leg = param + L::param_leg + i * L::kLegStride;
    const Vec3<real> a(leg[L::leg_a], leg[L::leg_a + 1], leg[L::leg_a + 2]);
    const Vec3<real> b(leg[L::leg_b], leg[L::leg_b + 1], leg[L::leg_b + 2]);
    d[i] = (T.t + T.R * a - b).norm();
  }
}

// The same at plate pose p (6 sines and cosines more).
template <typename real>
void legLengths(const real* param, const Vec6<real>& p, Vec6<real>& d) {
  legLengths(param, poseTransform(p), d);
}

// leg_too_short / leg_too_long of stage `stage` with leg lengths d (or its
// plate at T), naming the first leg outside [leg_min, leg_max]; ok when
// every leg is within its stroke.
template <typename real>
Status<real> checkStrokes(const Vec6<real>& d, const StageLimits<real>& lim, int stage) {
  for (int i = 0; i < 6; ++i) {
    if (!(d[i] >= lim.leg_min))  // NaN counts as too short
      return Status<real>::failure(StatusCode::leg_too_short, i, d[i], lim.leg_min).atStage(stage);
    if (d[i] > lim.leg_max) return Status<real>::failure(StatusCode::leg_too_long, i, d[i], lim.leg_max).atStage(stage);
  }
  return Status<real>::success();
}

template <typename real>
Status<real> checkStrokes(const real* param, const StageLimits<real>& lim, int stage, const Transform<real>& T) {
  if (lim.leg_min == -std::numeric_limits<real>::infinity() && lim.leg_max == std::numeric_limits<real>::infinity())
    return Status<real>::success();  // no strokes given: nothing to compute
  Vec6<real> d;
  legLengths(param, T, d);
  return checkStrokes(d, lim, stage);
}

namespace detail {

// Bounds on the largest eigenvalue of a symmetric positive semidefinite 6 x 6
// B after k trace-normalised squarings: with C_0 = B / tr B and C_j =
// C_{j-1}^2 / t_j, t_j = tr(C_{j-1}^2), lambda_max(C_{j-1}) = sqrt(t_j
// lambda_max(C_j)), and lambda_max(C_k) is in [1/6, 1] (trace 1, PSD). The
// bounds' ratio is 6^(1/2^k); every number stays in [1/6, 1], so nothing
// overflows in float.
template <typename real>
struct EigenBound {
  Mat6<real> C;
  real t[8];
  int k = 0;

  // B = X^T X (`transpose_first`) or X X^T, formed in C: no temporary.
  template <typename Matrix>
  void start(const Matrix& X, bool transpose_first) {
    if (transpose_first)
      C.noalias() = X.transpose() * X;
    else
      C.noalias() = X * X.transpose();
    C /= C.trace();
    k = 0;
  }
  // Not inlined: one squaring's temporary on the stack at a time.
  GSP_NOINLINE void square() {
    const Mat6<real> D = C * C;
    t[k] = D.trace();
    C = D / t[k];
    ++k;
  }
  real backFrom(real x) const {  // lambda_max(C_0) from lambda_max(C_k) = x
    for (int j = k - 1; j >= 0; --j)
      x = std::sqrt(t[j] * x);
    return x;
  }
  real low() const { return backFrom(real(1) / real(6)); }
  real high() const { return backFrom(real(1)); }
};

// small started on J^-1 J^-T: J^-1 written and gone from the stack before
// the squarings.
template <typename real, typename WriteInverse>
GSP_NOINLINE void startFromInverse(const WriteInverse& write_inverse, EigenBound<real>& small) {
  Mat6<real> Jinv;
  write_inverse(Jinv);
  small.start(Jinv, false);
}

}  // namespace detail

// Whether cond_2(J) = sigma_max / sigma_min <= limit, from J and its
// inverse. `bound` gets the bound that decided (an upper bound when within,
// a lower bound when not). Cheapest first: cond_2 <= ||J||_F ||J^-1||_F
// (decides every pose at least 6 times better conditioned than the limit:
// all of the main job), then squarings of J^T J and J^-1 J^-T (a few hundred
// flops each, only near the limit); a pose still undecided after 8 (the
// bounds 0.7 % apart) is refused, erring on the safe side.
//
// This form takes ||J^-1||_F and a callable that writes J^-1 (up to a row
// permutation) when the cheap test does not decide, so the common case never
// forms the inverse.
template <typename real, typename WriteInverse>
bool conditionWithin(const RowMat6<real>& J, real inverse_frobenius, const WriteInverse& write_inverse, real limit,
                     real& bound) {
  const real frobenius = J.norm() * inverse_frobenius;
  if (frobenius <= limit) {
    bound = frobenius;
    return true;
  }
  if (!(frobenius / real(6) <= limit)) {  // cond_2 >= ||J||_F ||J^-1||_F / 6; NaN is refused too
    bound = frobenius / real(6);
    return false;
  }
  detail::EigenBound<real> big, small;  // lambda_max(J^T J) = sigma_max^2, lambda_max(J^-1 J^-T) = sigma_min^-2
  big.start(J, true);
  detail::startFromInverse<real>(write_inverse, small);
  const real scale = frobenius * frobenius;  // tr(J^T J) tr(J^-1 J^-T)
  const real limit2 = limit * limit;
  for (int k = 0; k < 8; ++k) {
    big.square();
    small.square();
    const real high = scale * big.high() * small.high(), low = scale * big.low() * small.low();
    if (high <= limit2) {
      bound = std::sqrt(high);
      return true;
    }
    if (!(low <= limit2)) {
      bound = std::sqrt(low);
      return false;
    }
    if (k == 7) {
      bound = std::sqrt(high);
      return false;
    }
  }
  return false;  // not reached
}

// The same decision from J and its inverse at hand.
template <typename real>
bool conditionWithin(const RowMat6<real>& J, const Mat6<real>& Jinv, real limit, real& bound) {
  return conditionWithin<real>(
      J, Jinv.norm(), [&Jinv](Mat6<real>& out) { out = Jinv; }, limit, bound);
}

}  // namespace gsp::core
