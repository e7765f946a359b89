// The controllers of both stages (docs/model.md section 7) on the scalar type: the
// one implementation behind the runtime's controllerStep (double) and the
// firmware's gsp_controller_step (double) and gsp_controller_step_f (float).
// See gsp/controller.h for the laws and the units of their gains.
//
// Bad measurements: a NaN or Inf value (bad_measurement), a pose past a leg
// stroke (leg_too_short / leg_too_long, naming the stage, leg, length and
// limit) or too close to a singularity (near_singularity, with the bound on
// cond_2 J_d that decided and the limit), a non-finite result (not_finite):
// the step returns that Status and U is the safe output, the last good U held
// bit for bit. The limits are ControllerLimits (the defaults check nothing;
// the runtime passes its StageModels').
#pragma once

#include "gsp/core/coupled_model.h"
#include "gsp/core/pose_motion.h"
#include "gsp/core/workspace_checks.h"

namespace gsp::core {

enum class ControlLaw { paper_pd, computed_torque };

// Gains per stage; units in gsp/controller.h. The defaults of both laws
// (the paper's K_P = 1e4, K_D = 1e3) are these, and nowhere else. The
// integral gains (0: no integral action) are the runtime's integrator's
// (gsp/controller.h, integrateErrors); the laws add what it integrated,
// ControllerData::integral.
template <typename real>
struct ControllerGains {
  real kp1, kd1, kp2, kd2;
  real ki1 = 0, ki2 = 0;
  static ControllerGains paper() { return {real(1e4), real(1e3), real(1e4), real(1e3)}; }
  static ControllerGains computedTorque() { return {real(2500), real(100), real(2500), real(100)}; }
};

// What the plates' motion reference units give.
template <typename real>
struct PlateMeasurement {
  Vec6<real> p1 = Vec6<real>::Zero(), p1d = Vec6<real>::Zero();              // plate 1 in the world
  Vec6<real> p2_world = Vec6<real>::Zero(), p2d_world = Vec6<real>::Zero();  // plate 2 in the world
  // Plate 1's acceleration (pose coordinates, m/s^2 and rad/s^2): read on
  // the deck only, where the ship's motion sensor gives it and the
  // computed-torque law feeds it forward. In the lab the law uses plate 1's
  // commanded acceleration instead.
  Vec6<real> p1dd = Vec6<real>::Zero();
};

// The controller's workspace; only last_output carries from one step to the
// next (the safe output held on a bad step).
template <typename real>
struct ControllerData {
  ModelData<real> dyn;     // the coupled model (computed torque); upper_param is also the paper law's scratch
  Vec12<real> p, pd;       // the measured state in plate coordinates (p2 relative)
  PoseMotion<real> goal2;  // stage 2's desired relative motion
  // Plate 1's frame and stage 2's base frame as measured, and plate 2's
  // relative to it: computed once per step for the strokes, the relative
  // state and the paper law's gravity; here rather than on the stack.
  FrameMotion<real> plate1, base;
  Transform<real> plate2;
  Vec12<real> last_output = Vec12<real>::Zero();
  // Integral action's term per plate coordinate, added to the law's
  // (paper: to T, N and N m; computed torque: to a, m/s^2 and rad/s^2),
  // carried from step to step by whoever integrates it (the runtime's
  // integrateErrors); zero, as the firmware leaves it: a plain PD.
  Vec12<real> integral = Vec12<real>::Zero();
  // When set, stage 2's desired motion in its base frame (an excitation,
  // gsp excite) instead of plate 2's world goal seen from its base; the
  // caller keeps it alive and current. Null: the world goal, as the firmware
  // leaves it.
  const PoseMotion<real>* relative_goal2 = nullptr;
};

namespace detail {

// Column j of (L U)^-1 into x, by forward and back substitution on the LU
// of J_d^T (unit lower L, upper U; `pivot_inv` the inverses of U's
// diagonal).
template <typename real>
void inverseColumn(const Mat6<real>& LU, const real (&pivot_inv)[6], int j, real (&x)[6]) {
  for (int i = 0; i < 6; ++i)
    x[i] = i == j ? real(1) : real(0);
  for (int i = j + 1; i < 6; ++i) {
    real s = 0;
    for (int k = j; k < i; ++k)
      s -= LU(i, k) * x[k];
    x[i] = s;
  }
  for (int i = 5; i >= 0; --i) {
    real s = x[i];
    for (int k = i + 1; k < 6; ++k)
      s -= LU(i, k) * x[k];
    x[i] = s * pivot_inv[i];
  }
}

// J_d^-1 up to a row permutation, from the LU of J_d^T (P J_d^T = L U, so
// ((L U)^-1)^T = P J_d^-1): all conditionWithin's refinement needs, since a
// permutation changes neither the Frobenius norm nor the eigenvalues of
// J_d^-1 J_d^-T. Column by column into Jinv's rows, no 6 x 6 temporaries (a
// firmware's stack is small); Eigen's inverse() takes its blocked
// matrix-solve path, several times slower at 6 x 6.
template <typename real>
void inverseUpToPermutation(const Eigen::PartialPivLU<Mat6<real>>& lu, Mat6<real>& Jinv) {
  const Mat6<real>& LU = lu.matrixLU();
  real pivot_inv[6];
  for (int j = 0; j < 6; ++j)
    pivot_inv[j] = 1 / LU(j, j);
  for (int j = 0; j < 6; ++j) {
    real x[6];
    inverseColumn(LU, pivot_inv, j, x);
    for (int i = 0; i < 6; ++i)
      Jinv(j, i) = x[i];
  }
}

#if GSP_PACKED_KERNELS
// The sum of squares of (L U)^-1's entries with its six columns side by
// side in the lanes of a pack (lane j: column j, each entry by
// inverseColumn's operations in its order; the entries a column's
// substitution leaves at 0 stay exactly 0 when the factor is finite), the
// squares summed lane by lane, then across.
inline double inverseSquaresPacked(const Mat6<double>& LU, const double (&pivot_inv)[6]) {
  using P = simd::Pack<double, 8>;
  P x[6];
  for (int i = 0; i < 6; ++i) {
    x[i] = P(0.0);
    x[i].set_lane(i, 1.0);
  }
  for (int i = 1; i < 6; ++i)
    for (int k = 0; k < i; ++k)
      x[i] = x[i] - P(LU(i, k)) * x[k];
  for (int i = 5; i >= 0; --i) {
    P s = x[i];
    for (int k = i + 1; k < 6; ++k)
      s = s - P(LU(i, k)) * x[k];
    x[i] = s * P(pivot_inv[i]);
  }
  P squares(0.0);
  for (int i = 0; i < 6; ++i)
    squares += x[i] * x[i];
  double sum = 0;
  for (int j = 0; j < 6; ++j)
    sum += squares.lane(j);
  return sum;
}
#endif

// ||J_d^-1||_F from the same LU without forming the inverse: the columns of
// (L U)^-1 by substitution, summed in squares (half the cost of the inverse,
// which only the rare refinement near the limit needs); on a target with
// vector units all six columns at once, and one by one where that meets a
// factor that is not finite (its zeros would not stay zeros).
template <typename real>
real inverseFrobenius(const Eigen::PartialPivLU<Mat6<real>>& lu) {
  const Mat6<real>& LU = lu.matrixLU();
  real pivot_inv[6];
  for (int j = 0; j < 6; ++j)
    pivot_inv[j] = 1 / LU(j, j);
#if GSP_PACKED_KERNELS
  if constexpr (kPacked<real>) {
    const double sum = inverseSquaresPacked(LU, pivot_inv);
    if (std::isfinite(sum)) return std::sqrt(sum);
  }
#endif
  real sum = 0;
  for (int j = 0; j < 6; ++j) {
    real x[6];
    inverseColumn(LU, pivot_inv, j, x);
    for (int i = 0; i < 6; ++i)
      sum += x[i] * x[i];
  }
  return std::sqrt(sum);
}

// U = J_d^-T tau for one stage (the LU and solve of stageLegForces, so the
// bits are the same), refused when cond_2(J_d) may exceed `max_condition`.
// The inverse for the bound is only formed when there is a limit.
template <typename real>
Status<real> checkedLegForces(const RowMat6<real>& Jd, const Vec6<real>& tau, real max_condition, int stage,
                              Eigen::Ref<Vec6<real>> U) {
  const Eigen::PartialPivLU<Mat6<real>> lu(Jd.transpose());
  if (!(std::abs(lu.determinant()) > 0)) return Status<real>::failure(StatusCode::singular_matrix).atStage(stage);
  if (max_condition < std::numeric_limits<real>::infinity()) {
    real bound;
    const auto inverse = [&lu](Mat6<real>& Jinv) { inverseUpToPermutation(lu, Jinv); };
    if (!conditionWithin<real>(Jd, inverseFrobenius(lu), inverse, max_condition, bound))
      return Status<real>::failure(StatusCode::near_singularity, -1, bound, max_condition).atStage(stage);
  }
  U = luSolve(lu, tau);
  return Status<real>::success();
}

template <typename real>
FrameMotion<real> upperBaseMotion(const DualStageParameters<real>& m, const Vec6<real>& p1, const Vec6<real>& p1d,
                                  const Vec6<real>& a1) {
  return mountedMotion(frameMotion(PoseMotion<real>{p1, p1d, a1}), m.mount);
}

// Plate 2's still world goal as seen from stage 2's moving base. Not
// inlined: its frame motions leave the stack before the laws' kernels run.
template <typename real>
GSP_NOINLINE PoseMotion<real> relativeGoal(const FrameMotion<real>& base, const Vec6<real>& goal2) {
  return poseMotion(relativeMotion(base, frameMotion(stillPose(goal2))));
}

// One stage of the paper's law: T = K_P e + K_D e' + Pbar - Qbar at the
// stage's pose p (rate pd, in its base frame), U = J_d^-T T. Not inlined:
// one stage's J_d at a time on the stack.
template <typename real>
GSP_NOINLINE Status<real> paperStage(const real* param, real leg_damping, const StageLimits<real>& lim, int stage,
                                     real kp, real kd, const real* integral, const PoseMotion<real>& goal,
                                     const real* p, const real* pd, real* U) {
  RowMat6<real> Jd;
  Vec6<real> T;
  taskGravity(p, param, Jd.data(), T.data());  // T = Pbar first
  // Qbar = J_d^T (-c_d d'), d' = J_d p' (legDamping), by hand: Eigen's
  // products would put their temporaries on the stack.
  real legs_rate[6];
  for (int i = 0; i < 6; ++i) {
    real v = 0;
    for (int j = 0; j < 6; ++j)
      v += Jd(i, j) * pd[j];
    legs_rate[i] = -leg_damping * v;
  }
  for (int j = 0; j < 6; ++j) {
    real qbar = 0;
    for (int i = 0; i < 6; ++i)
      qbar += Jd(i, j) * legs_rate[i];
    T[j] += kp * (goal.p[j] - p[j]) + kd * (goal.pd[j] - pd[j]) + integral[j] - qbar;
  }
  return checkedLegForces<real>(Jd, T, lim.max_condition, stage, Eigen::Map<Vec6<real>>(U));
}

template <typename real>
Status<real> paperPd(const DualStageParameters<real>& m, const ControllerLimits<real>& lim,
                     const ControllerGains<real>& g, ControllerData<real>& d, const FrameMotion<real>& base,
                     const PoseMotion<real>& ref1, const Vec6<real>& goal2, Vec12<real>& U) {
  if (m.mounting == Mounting::deck) {
    U.template head<6>().setZero();
  } else if (Status<real> s = paperStage<real>(m.lower_param, m.lower_leg_damping, lim.lower, 1, g.kp1, g.kd1,
                                               d.integral.data(), ref1, d.p.data(), d.pd.data(), U.data());
             !s.ok()) {
    return s;
  }
  // Stage 2 on its own, gravity in its base frame from plate 1's measured
  // orientation (`base`, plate 1's measured motion composed with the
  // mount); the base's motion is not compensated.
  d.goal2 = d.relative_goal2 ? *d.relative_goal2 : relativeGoal(base, goal2);
  for (int k = 0; k < layout::kParam; ++k)
    d.dyn.upper_param[k] = m.upper_param[k];
  setBaseGravity<real>(d.dyn.upper_param, base.T.R.transpose() * m.gravity);
  return paperStage<real>(d.dyn.upper_param, m.upper_leg_damping, lim.upper, 2, g.kp2, g.kd2, d.integral.data() + 6,
                          d.goal2, d.p.data() + 6, d.pd.data() + 6, U.data() + 6);
}

// Computed torque's commanded accelerations a = p_d'' + K_D e' + K_P e: plate
// 1 follows its reference in the lab (on the deck it moves with the ship,
// and its measured acceleration `p1dd` is fed forward); stage 2 follows the
// goal as seen from its base, which moves with plate 1's commanded (on the
// deck: measured) acceleration, into d.goal2. Not inlined: its frame
// motions are gone from the stack before the model's kernels run (the
// firmware's step keeps within a small stack).
template <typename real>
GSP_NOINLINE void commandedAccelerations(const DualStageParameters<real>& m, const ControllerGains<real>& g,
                                         ControllerData<real>& d, const PoseMotion<real>& ref1, const Vec6<real>& p1dd,
                                         const Vec6<real>& goal2, Vec12<real>& a) {
  const Vec6<real> p1 = d.p.template head<6>(), p1d = d.pd.template head<6>(), p2 = d.p.template tail<6>(),
                   p2d = d.pd.template tail<6>();
  if (m.mounting == Mounting::deck)
    a.template head<6>() = p1dd;
  else
    a.template head<6>() = ref1.pdd + g.kd1 * (ref1.pd - p1d) + g.kp1 * (ref1.p - p1) + d.integral.template head<6>();
  d.goal2 = d.relative_goal2 ? *d.relative_goal2
                             : relativeGoal(upperBaseMotion<real>(m, p1, p1d, Vec6<real>(a.template head<6>())), goal2);
  a.template tail<6>() =
      d.goal2.pdd + g.kd2 * (d.goal2.pd - p2d) + g.kp2 * (d.goal2.p - p2) + d.integral.template tail<6>();
}

// In the lab plate 1 follows its reference under stage 1's law; on the deck
// it moves with the ship, and its measured acceleration `p1dd` is fed forward.
template <typename real>
Status<real> computedTorque(const DualStageParameters<real>& m, const ControllerLimits<real>& lim,
                            const ControllerGains<real>& g, ControllerData<real>& d, const PoseMotion<real>& ref1,
                            const Vec6<real>& p1dd, const Vec6<real>& goal2, Vec12<real>& U) {
  const bool deck = m.mounting == Mounting::deck;
  Vec12<real> a;
  commandedAccelerations(m, g, d, ref1, p1dd, goal2, a);
  if (Status<real> s = deck ? computeMountedModel(m, d.dyn, d.p, d.pd) : computeCoupledModel(m, d.dyn, d.p, d.pd);
      !s.ok())
    return s;
  const CoupledModel<real>& c = d.dyn.model;
  Vec12<real> tau = c.Cbar_pd + c.Pbar - c.Qbar;
  // A coefficient-wise product: Eigen's matrix-vector kernel is 1 kB of a
  // firmware's .text for one 12 x 12 product.
  tau.noalias() += c.Mbar.lazyProduct(a);
  if (deck)
    U.template head<6>().setZero();
  else if (Status<real> s =
               checkedLegForces<real>(c.Jd1, tau.template head<6>(), lim.lower.max_condition, 1, U.template head<6>());
           !s.ok())
    return s;
  return checkedLegForces<real>(c.Jd2, tau.template tail<6>(), lim.upper.max_condition, 2, U.template tail<6>());
}

template <typename real>
bool finite(const PlateMeasurement<real>& meas, Mounting mounting) {
  return meas.p1.allFinite() && meas.p1d.allFinite() && meas.p2_world.allFinite() && meas.p2d_world.allFinite() &&
         (mounting == Mounting::lab || meas.p1dd.allFinite());
}

// measuredPlateState with stage 2's base motion `base` already computed;
// plate 2's motion relative to it is returned. Not inlined: its frame
// motions leave the stack before the law runs.
template <typename real>
GSP_NOINLINE FrameMotion<real> plateState(const FrameMotion<real>& base, const PlateMeasurement<real>& meas,
                                          Vec12<real>& p, Vec12<real>& pd) {
  FrameMotion<real> rel = relativeMotion(base, frameMotion(poseWithRate(meas.p2_world, meas.p2d_world)));
  const PoseMotion<real> rel_pose = poseMotion(rel);
  p << meas.p1, rel_pose.p;
  pd << meas.p1d, rel_pose.pd;
  return rel;
}

}  // namespace detail

// The measured state in plate coordinates: p2 and p2' relative to stage 2's
// base, from the world measurements.
template <typename real>
void measuredPlateState(const DualStageParameters<real>& m, const PlateMeasurement<real>& meas, Vec12<real>& p,
                        Vec12<real>& pd) {
  detail::plateState(detail::upperBaseMotion<real>(m, meas.p1, meas.p1d, Vec6<real>::Zero()), meas, p, pd);
}

// The safe output before the first step: the leg forces that hold `p_hold`
// (plate coordinates) still on the coupled model (on the deck: stage 2's on
// a still deck). last_output is left as it was on failure.
template <typename real>
Status<real> initController(const DualStageParameters<real>& m, ControllerData<real>& d, const Vec12<real>& p_hold) {
  const Vec12<real> zero = Vec12<real>::Zero();
  return m.mounting == Mounting::deck ? deckInverseDynamics<real>(m, d.dyn, p_hold, zero, zero, d.last_output)
                                      : coupledInverseDynamics<real>(m, d.dyn, p_hold, zero, zero, d.last_output);
}

// The measured state in plate coordinates, as an estimator gives it: p and
// p' (plate 1 in the world, plate 2 relative to stage 2's base) and, on the
// deck, plate 1's acceleration.
template <typename real>
struct PlateState {
  Vec12<real> p = Vec12<real>::Zero(), pd = Vec12<real>::Zero();
  Vec6<real> p1dd = Vec6<real>::Zero();
};

namespace detail {

// Plate 1's frame motion and stage 2's base's from plate 1's pose and rate,
// into d. Not inlined: its temporaries leave the stack before the law runs.
template <typename real>
GSP_NOINLINE void measuredFrames(const DualStageParameters<real>& m, ControllerData<real>& d, const Vec6<real>& p1,
                                 const Vec6<real>& p1d) {
  d.plate1 = frameMotion(PoseMotion<real>{p1, p1d, Vec6<real>::Zero()});
  d.base = mountedMotion(d.plate1, m.mount);
}

// The limits and the law on the state in d.p, d.pd; `plate1` and `base` are
// plate 1's and stage 2's base's frames, `plate2` plate 2's relative to it.
template <typename real>
Status<real> checkedStep(const DualStageParameters<real>& m, const ControllerLimits<real>& lim, ControlLaw law,
                         const ControllerGains<real>& g, ControllerData<real>& d, const Transform<real>& plate1,
                         const FrameMotion<real>& base, const Transform<real>& plate2, const PoseMotion<real>& ref1,
                         const Vec6<real>& p1dd, const Vec6<real>& goal2) {
  // On the deck plate 1 is the ship: no stage 1 legs to check.
  Status<real> s =
      m.mounting == Mounting::deck ? Status<real>::success() : checkStrokes(m.lower_param, lim.lower, 1, plate1);
  if (s.ok()) s = checkStrokes(m.upper_param, lim.upper, 2, plate2);
  if (!s.ok()) return s;
  Vec12<real> out;
  s = law == ControlLaw::paper_pd ? paperPd(m, lim, g, d, base, ref1, goal2, out)
                                  : computedTorque(m, lim, g, d, ref1, p1dd, goal2, out);
  if (s.ok() && !out.allFinite()) s = Status<real>::failure(StatusCode::not_finite);
  // On the deck stage 1 has no legs: its forces are zero.
  if (s.ok() && m.mounting == Mounting::lab) s = checkLegForces(out.data(), lim.lower, 1);
  if (s.ok()) s = checkLegForces(out.data() + 6, lim.upper, 2);
  if (s.ok()) d.last_output = out;
  return s;
}

}  // namespace detail

// One controller step: the leg forces U = (U1, U2). `ref1` is plate 1's
// reference motion in the world, `goal2` plate 2's world goal. On the deck
// ref1 is not read and U1 is zero. The measured poses are checked against
// `lim` first (strokes every tick, both stages, before the law runs; the
// condition number on the J_d each law computes anyway). On any failure U
// is the safe output, the last good U, held, and the Status names the stage
// and the limit.
template <typename real>
GSP_NOINLINE Status<real> controllerStep(const DualStageParameters<real>& m, const ControllerLimits<real>& lim,
                                         ControlLaw law, const ControllerGains<real>& g, ControllerData<real>& d,
                                         const PlateMeasurement<real>& meas, const PoseMotion<real>& ref1,
                                         const Vec6<real>& goal2, Vec12<real>& U) {
  Status<real> s = Status<real>::failure(StatusCode::bad_measurement);
  if (detail::finite(meas, m.mounting)) {
    // Stage 2's base as measured: the relative state and the paper law's
    // gravity both need it.
    // Each plate's transform serves its stroke check too: no angle's sine
    // is computed twice.
    detail::measuredFrames(m, d, meas.p1, meas.p1d);
    d.plate2 = detail::plateState(d.base, meas, d.p, d.pd).T;
    s = detail::checkedStep(m, lim, law, g, d, d.plate1.T, d.base, d.plate2, ref1, meas.p1dd, goal2);
  }
  U = d.last_output;
  return s;
}

// The same step on the state in plate coordinates (an estimator's, or the
// leg encoders' through forward kinematics): no world poses to convert.
template <typename real>
GSP_NOINLINE Status<real> controllerStep(const DualStageParameters<real>& m, const ControllerLimits<real>& lim,
                                         ControlLaw law, const ControllerGains<real>& g, ControllerData<real>& d,
                                         const PlateState<real>& state, const PoseMotion<real>& ref1,
                                         const Vec6<real>& goal2, Vec12<real>& U) {
  Status<real> s = Status<real>::failure(StatusCode::bad_measurement);
  if (state.p.allFinite() && state.pd.allFinite() && (m.mounting == Mounting::lab || state.p1dd.allFinite())) {
    d.p = state.p;
    d.pd = state.pd;
    detail::measuredFrames<real>(m, d, state.p.template head<6>(), state.pd.template head<6>());
    d.plate2 = poseTransform<real>(state.p.template tail<6>());
    s = detail::checkedStep(m, lim, law, g, d, d.plate1.T, d.base, d.plate2, ref1, state.p1dd, goal2);
  }
  U = d.last_output;
  return s;
}

// The same without limits: only NaN, Inf and singular J_d are refused.
template <typename real>
Status<real> controllerStep(const DualStageParameters<real>& m, ControlLaw law, const ControllerGains<real>& g,
                            ControllerData<real>& d, const PlateMeasurement<real>& meas, const PoseMotion<real>& ref1,
                            const Vec6<real>& goal2, Vec12<real>& U) {
  return controllerStep(m, ControllerLimits<real>{}, law, g, d, meas, ref1, goal2, U);
}

}  // namespace gsp::core
