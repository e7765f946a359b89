// Task-space kernels (docs/model.md section 5): functions of the plate pose and
// rates alone. Each leg's coordinates are bound in closed form from its leg
// vector l_i = t + R a_i - b_i, with theta and psi entering only through
// sines and cosines obtained algebraically from the leg axis, so these
// kernels need no inverse trigonometric functions. The per-leg work is one
// helper called six times with the leg's parameters.
#pragma once

#include "kernel.h"

namespace gsp::derive {

struct StageDerivation;

// Inverse kinematics: d, the legs' angle sines and cosines, q', H and s.
Kernel task_kinematics_kernel(const StageDerivation& d);
// Leg lengths and J_d alone (forward kinematics, workspace checks).
Kernel task_jacobian_kernel(const StageDerivation& d);
// The paper's controller terms: J_d and Pbar.
Kernel task_gravity_kernel(const StageDerivation& d);
// The reduced model of a stage on a fixed base: J_d, Mbar, Cbar p', Pbar and
// the legs' length accelerations at p'' = 0 (the drives' reflected inertia).
Kernel task_space_kernel(const StageDerivation& d);
// The reduced model of a stage whose base moves with a given twist, over
// (base twist, plate pose): J_d and the 12 x 12 Mbar, Cbar, Pbar, with
// gravity in the base frame, and the legs' length accelerations at p'' = 0
// (relative to the base: d depends on p alone). Independent of the base pose.
Kernel moving_task_space_kernel(const StageDerivation& d);
// The regressor of a stage on a fixed base: Y(p, p', p'') theta = J_d^T U
// for the standard parameters theta, kRegressorColumns of them: per leg its
// three bodies' inertial parameters (param's order), its reflected mass and
// viscous friction, then the plate's (with its payload). A leg's Coulomb
// friction is its J_d row times its friction law's shape, in closed form
// where the law is (the runtime): J_d is an output too.
inline constexpr int kRegressorLegColumns = 3 * 10 + 2;
inline constexpr int kRegressorColumns = 6 * kRegressorLegColumns + 10;
Kernel task_regressor_kernel(const StageDerivation& d);
// The same on a moving base, over (base twist, plate pose) as
// moving_task_space: Y(p, p', p'', twist, twist') theta = J_d^T U.
Kernel moving_task_regressor_kernel(const StageDerivation& d);
// The base frame's twist in its own axes from the base pose and rates:
// twist = A base', its bias A' base', and world gravity in base axes.
Kernel base_twist_kernel(const StageDerivation& d);

}  // namespace gsp::derive
