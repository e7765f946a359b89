// The plates' state from the leg encoders (docs/model.md section 7,
// "Measurements and estimation") on the scalar type: both plates' poses by
// forward kinematics of the twelve measured lengths, warm-started from the
// estimator's prediction, then the estimator. The runtime's simulation and
// the firmware's encoder-input step share it.
#pragma once

#include "gsp/core/control_laws.h"
#include "gsp/core/forward_kinematics.h"
#include "gsp/core/plate_estimator.h"

namespace gsp::core {

// Both plates' plate coordinates (p1 in the world, p2 relative to stage 2's
// base) from the 12 measured leg lengths: each stage's lengths against its
// stroke in `lim`, then forward kinematics from the seed in `p`, at most
// `iterations` Newton steps to `tolerance` (m), and at least
// `min_iterations` (forwardKinematics). On the deck stage 1 has no legs and
// p1 is left as seeded. A failure names the stage; `p` then holds what was
// solved so far.
template <typename real>
Status<real> platesFromLegs(const DualStageParameters<real>& m, const ControllerLimits<real>& lim,
                            const Vec12<real>& legs, int iterations, real tolerance, Vec12<real>& p,
                            int min_iterations = 0) {
  const real* params[2] = {m.lower_param, m.upper_param};
  const StageLimits<real>* limits[2] = {&lim.lower, &lim.upper};
  for (int k = m.mounting == Mounting::deck ? 1 : 0; k < 2; ++k) {
    const Vec6<real> lengths = legs.template segment<6>(6 * k);
    if (Status<real> s = checkLegLengths(lengths.data(), *limits[k], k + 1); !s.ok()) return s;
    Vec6<real> pk = p.template segment<6>(6 * k);
    KinematicsResult<real> r;
    const Status<real> s = forwardKinematics(params[k], lengths, iterations, tolerance, pk, r, min_iterations);
    if (!s.ok()) return s.atStage(k + 1);
    p.template segment<6>(6 * k) = pk;
  }
  return Status<real>::success();
}

// Where the estimator expects the plates one period on: forward
// kinematics' warm start.
template <typename real>
void predictedPlates(const EstimatorTuning<real>& t, const PlateEstimator<real>& e, Vec12<real>& p) {
  const real T = t.period;
  for (int i = 0; i < 12; ++i)
    p[i] = e.x[i][0] + T * e.x[i][1] + T * T / 2 * e.x[i][2];
}

// One tick of the encoders: the plates from the lengths (seeded with the
// estimator's prediction, at least one Newton step from it), the estimator
// stepped on them (or, when they
// cannot be solved, only predicted), and the estimate now into `state`.
// `deck_p`, `deck_pd` are plate 1's measured pose and rate on the deck
// (the ship's motion reference unit; not read in the lab; NaN or Inf there
// is refused as not_finite at stage 1). The estimator
// must have been started. `P_now`, when given, receives the estimate's
// covariance (estimateNow).
// Not inlined: its vectors leave the stack before the law runs.
template <typename real>
GSP_NOINLINE Status<real> plateStateFromLegs(const DualStageParameters<real>& m, const ControllerLimits<real>& lim,
                                             const EstimatorTuning<real>& t, int iterations, real tolerance,
                                             PlateEstimator<real>& e, const Vec12<real>& legs, const Vec6<real>& deck_p,
                                             const Vec6<real>& deck_pd, PlateState<real>& state,
                                             real (*P_now)[6] = nullptr) {
  Vec12<real> z, zd = Vec12<real>::Zero();
  predictedPlates(t, e, z);
  Status<real> s = Status<real>::success();
  if (m.mounting == Mounting::deck) {
    z.template head<6>() = deck_p;
    zd.template head<6>() = deck_pd;
    // A NaN from the unit would stay in the estimate for good.
    if (!deck_p.allFinite() || !deck_pd.allFinite()) s = Status<real>::failure(StatusCode::not_finite).atStage(1);
  }
  if (s.ok()) s = platesFromLegs(m, lim, legs, iterations, tolerance, z, 1);
  if (s.ok())
    estimatorStep(t, e, z, zd);
  else
    estimatorPredict(t, e);
  Vec12<real> pdd;
  estimateNow(t, e, state.p, state.pd, pdd, P_now);
  state.p1dd = pdd.template head<6>();
  return s;
}

}  // namespace gsp::core
