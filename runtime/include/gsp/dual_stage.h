// The dual stage (docs/model.md section 6) in the 12 plate coordinates
// p = (p1, p2): p1 the lower plate's pose in the world, p2 the upper plate's
// pose in its base frame (plate 1's frame composed with the mount).
//
// Coupled model (the physics): stage 2's energies use absolute velocities and
// world gravity, so its inertia and weight load plate 1:
//   Mbar(p) p'' + Cbar_pd + Pbar = [J_d1^T U1 ; J_d2^T U2] + Qbar.
// Decoupled model (the paper's eq. 31): each stage on its own still base,
// stage 2 with gravity in its base frame; block-diagonal.
//
// On the deck (makeDeckModel) stage 2 stands on the ship: plate 1 is the
// ship's frame at its motion reference point, moving as the ship moves
// (prescribed, not integrated), and there is no lower stage.
//
// The maths is the core's (gsp/core/coupled_model.h); these calls hand it
// the model's view. The 84 x 84 KKT check path is in gsp/kkt_check.h.
#pragma once

#include "gsp/core/coupled_model.h"
#include "gsp/core/workspace_checks.h"
#include "gsp/pose.h"
#include "gsp/stage_dynamics.h"

namespace gsp {

using Mounting = core::Mounting;

struct DualStageModel {
  StageModel lower, upper;  // upper.param carries the mount and world gravity; on the deck lower is unused
  Transform mount;          // stage 2's base frame in plate 1's frame (on the deck: the lever arm)
  Mounting mounting = Mounting::lab;

  // What the core reads: both parameter arrays (this model's own, so it
  // must outlive the view), the mount, gravity and the leg damping.
  core::DualStageParameters<double> view() const;
  // The strokes and condition limits the controller checks.
  core::ControllerLimits<double> limits() const;
};

// Throws std::invalid_argument when the robots' gravities differ.
DualStageModel makeDualStageModel(const StageModel& lower, const StageModel& upper,
                                  const Transform& mount = Transform{});

// Stage 2 on a ship's deck: `mount` is its base frame in the ship frame
// (the lever arm from the motion reference point, and the base's turn).
DualStageModel makeDeckModel(const StageModel& upper, const Transform& mount);

// Plate 2's world pose with the deck at rest and stage 2 at its home: the
// goal a deck-mounted stage holds by default.
Vector6d deckGoal(const DualStageModel& m);

// Plate poses putting plate 2 at `plate2_world` with stage 2 at its home
// (mid-stroke, level in its base) and plate 1 level below it.
Vector12d dualHome(const DualStageModel& m, const Vector6d& plate2_world);

using CoupledModel = core::CoupledModel<double>;
// The reduced model's workspace (6.5 kB): the model, stage 2's base motion
// and parameters, and Mbar's Cholesky factor. Fixed-size: no heap.
using DualStageData = core::DualStageData<double>;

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

// The deck's plant: p'' = (p1dd, p2'') with plate 1's acceleration p1dd
// prescribed; U1 is not read.
Status deckForwardDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                           const Vector6d& p1dd, const Vector12d& U, Vector12d& pdd);
// U = (0, U2) from p'' on the deck.
Status deckInverseDynamics(const DualStageModel& m, DualStageData& d, const Vector12d& p, const Vector12d& pd,
                           const Vector12d& pdd, Vector12d& U);

// Solves Mbar p'' = rhs with the last computed model (forward dynamics).
using core::solveAccelerations;

}  // namespace gsp
