// The dual stage as a MuJoCo model (MJCF text), written from gsp's robots.
//
// Each leg is a chain of bodies as in docs/model.md section 4: the base cross
// on a hinge theta (the universal joint's first axis, x of the joint frame
// Rz(phi_b,i)), the cylinder on a hinge psi (the turned y axis), the piston on
// a slide d along the leg axis and the top cross welded to the piston at the
// top joint centre c_i. The spherical top joint closes each leg onto its plate
// with an equality `connect` (a ball joint as a constraint). The plates are
// free bodies; stage 2's base crosses hang from plate 1 through the mount.
// So each stage has 6 + 18 degrees of freedom and 18 closure rows, the
// paper's 24 coordinates and 18 loop equations, and the legs cannot spin about
// their axes (the universal joint), as in gsp. No geoms, no contacts, no
// joint friction or limits; the legs' damping and reflected inertia become
// the slide joints' damping and armature when the robots have them.
//
// The bodies are placed at both stages' home poses with the joints' `ref`
// at the home values, so MuJoCo's qpos holds gsp's d, theta, psi as they are
// and the closures are exact in the model's reference configuration (MuJoCo
// takes each connect's plate-side anchor from it).
#pragma once

#include "gsp/dual_stage.h"

#include <string>

namespace gsp::peer {

enum class Closures {
  mujoco_default,  // MuJoCo's default impedance (solimp 0.9 0.95 0.001): soft closures
  stiffest,        // solimp 0.9999 0.9999: the hardest constraint MuJoCo models
};

// Stage 1 or 2, leg 1..6, coordinate "theta", "psi" or "d".
std::string legJointName(int stage, int leg, const char* coordinate);
// "plate1", "plate2": the plates' bodies and their free joints.
std::string plateName(int stage);

// Throws std::invalid_argument when a stage's home pose has no inverse kinematics.
std::string mjcfDualStage(const DualStageModel& m, Closures closures);

}  // namespace gsp::peer
