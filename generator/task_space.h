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
// The reduced model of a stage on a fixed base: J_d, Mbar, Cbar p', Pbar.
Kernel task_space_kernel(const StageDerivation& d);
// The reduced model of a stage whose base moves with a given twist, over
// (base twist, plate pose): J_d and the 12 x 12 Mbar, Cbar, Pbar, with
// gravity in the base frame. Independent of the base pose.
Kernel moving_task_space_kernel(const StageDerivation& d);
// The base frame's twist in its own axes from the base pose and rates:
// twist = A base', its bias A' base', and world gravity in base axes.
Kernel base_twist_kernel(const StageDerivation& d);

}  // namespace gsp::derive
