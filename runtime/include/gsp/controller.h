// The controllers of both stages (docs/model.md section 7). Each sees what the
// plates' motion reference units give: the world pose of each plate and its
// rate. Stage 2's goal is a fixed world pose of plate 2.
//
// paper_pd: the paper's eq. 40 per stage, T_k = K_P e_k + K_D e_k' + Pbar_k
//   - Qbar_k, U_k = J_d,k^-T T_k, each stage compensated with its own
//   single-stage model; stage 2's gravity term is expressed in its base frame
//   from plate 1's measured orientation, and its base motion is not
//   compensated. Gains in N/m (N m/rad) and N s/m (N m s/rad).
// computed_torque: on the coupled model, U = J_d^-T (Mbar a + Cbar p' + Pbar -
//   Qbar) with a = p_d'' + K_D e' + K_P e; stage 2's desired relative motion
//   p2_d, p2_d', p2_d'' follows from the goal and plate 1's measured motion
//   and commanded acceleration (base-motion compensation). Gains in 1/s^2
//   and 1/s.
// Either law takes integral action as an option (integrateErrors below).
#pragma once

#include "gsp/core/control_laws.h"
#include "gsp/dual_stage.h"

namespace gsp {

using ControlLaw = core::ControlLaw;
using ControllerGains = core::ControllerGains<double>;  // ::paper(), ::computedTorque()
using PlateMeasurement = core::PlateMeasurement<double>;
// The measured state in plate coordinates (p2 relative), as the estimator
// gives it, and on the deck plate 1's acceleration.
using PlateState = core::PlateState<double>;
// The step's workspace (5.6 kB): the measured state, stage 2's goal, the
// coupled model the computed-torque law builds, and the safe output, the
// only member carried from one step to the next.
using ControllerData = core::ControllerData<double>;

// Prepares the workspace; the safe output starts as the leg forces that hold
// `p_hold` (plate coordinates) still on the coupled model.
Status initController(const DualStageModel& m, ControllerData& data, const Vector12d& p_hold);

// Integral action, off while ki1 = ki2 = 0 (ControllerGains): after a step
// that succeeded, data.integral += K_I e dt per plate coordinate, e the
// step's own position error (plate 1 against ref1, plate 2 against its
// goal as seen from its base, as the law's K_P term has them), and the
// next step adds it: the paper's law T += K_I integral of e (ki in N/(m s)
// and N m/(rad s)), computed torque a += K_I integral of e (1/s^3). A
// refused step integrates nothing, so a held output winds nothing up. On
// the deck stage 1 has no law.
void integrateErrors(const DualStageModel& m, const ControllerGains& g, ControllerData& data, const PoseMotion& ref1,
                     double dt);

// A bumpless start for the paper's law with integral action: data.integral
// preloaded so that the law's forces at `p_hold` at rest, with no error,
// are initController's hold on the coupled model (stage 1 then carries the
// M600's weight, which its single-stage gravity term leaves out, from the
// first tick). Computed torque's model is the hold's: nothing to preload.
Status preloadIntegral(const DualStageModel& m, ControllerData& data, const Vector12d& p_hold);

// The measured state in plate coordinates: p2 and p2' relative to stage 2's
// base, from the world measurements.
void measuredPlateState(const DualStageModel& m, const PlateMeasurement& meas, Vector12d& p, Vector12d& pd);

// One controller step: the leg forces U = (U1, U2). `ref1` is plate 1's
// reference motion (pose, rate and acceleration in the world), `goal2` plate
// 2's world goal. It never outputs NaN or Inf. A bad measurement is refused
// with its status and the safe output, the last good U held bit for bit
// (before the first good step, initController's hold):
//   bad_measurement     a measured value is NaN or Inf;
//   not_finite          the result is NaN or Inf;
//   leg_too_short/long  a measured pose puts a leg outside [leg_min, leg_max]
//                       of its StageModel (checked every tick, both stages);
//   near_singularity    cond_2(J_d) at a measured pose exceeds the stage's
//                       StageModel::max_condition (gsp simulate
//                       --max-condition); value is the exact condition number;
//   singular_matrix, unreachable  J_d singular, or no leg configuration.
// Status::stage says which stage. The condition check costs one 6 x 6
// inverse per stage and tick; only poses within a factor 6 of the limit
// take the longer bound (gsp/core/workspace_checks.h), and one within 0.7 %
// of it is refused.
Status controllerStep(const DualStageModel& m, ControlLaw law, const ControllerGains& g, ControllerData& data,
                      const PlateMeasurement& meas, const PoseMotion& ref1, const Vector6d& goal2, Vector12d& U);

// The same step on the state in plate coordinates: what the estimator
// gives, without the round trip through the world poses.
Status controllerStep(const DualStageModel& m, ControlLaw law, const ControllerGains& g, ControllerData& data,
                      const PlateState& state, const PoseMotion& ref1, const Vector6d& goal2, Vector12d& U);

}  // namespace gsp
