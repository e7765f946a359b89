// From identified base parameters back to a robot (docs/model.md section
// 13): standard parameters that reproduce them and that real bodies can
// have. A body's ten parameters (m, h = m c, I about its frame's origin)
// are those of a non-negative mass density exactly when its pseudo-inertia
//   J = [ tr(I)/2 1 - I , h ; h^T , m ]
// is positive semidefinite (Wensing, Kim and Slotine 2017): that holds the
// mass positive, the inertia about the centre of mass positive definite and
// within the triangle inequality. The set of such parameters is convex, and
// so is the set that reproduces the base parameters: alternating
// projections between them (each body's J clipped to eigenvalues >= a
// floor, then the least correction back onto the base parameters, both in
// parameters scaled by each body's nominal mass and size) start from the
// nominal robot and end on the base parameters exactly; where the sets do
// not meet, what is left is reported body by body.
#pragma once

#include "gsp/regressor.h"
#include "gsp/robot_description.h"

#include <string>
#include <vector>

namespace gsp {

// J of ten parameters in the kernel layout's order (m, h, Ixx, Iyy, Izz, Ixy, Ixz, Iyz).
Eigen::Matrix4d pseudoInertia(const double* v);

struct ConsistentParameters {
  StandardParameters theta;
  int iterations = 0;
  double base_mismatch = 0;  // largest |beta(theta) - beta| over max(|beta|, 1e-9)
  // "leg 3 piston: smallest pseudo-inertia eigenvalue -0.012 kg m^2", one per
  // body or drive term left inconsistent; empty when every one is physical.
  std::vector<std::string> violations;
};

// `nominal` in the robot's standard parameters; `offsets` what the written
// robot keeps apart from each body (the top cross fixed to each piston: its
// written piston is theta minus it), so that the bodies written are the
// ones held physical.
ConsistentParameters consistentParameters(const StandardParameters& nominal, const StandardParameters& offsets,
                                          const BaseParameters& basis, const Eigen::VectorXd& beta,
                                          int max_iterations = 2000);

// The robot `nominal` with its bodies and drives from theta (the top
// cross and the payload as `nominal` has them: theta's piston and plate
// hold them too) and each leg's Coulomb force; the screw lead, the
// Stribeck rise and the force loop stay as `nominal` states them.
RobotDescription robotWithParameters(const RobotDescription& nominal, const StandardParameters& theta,
                                     const Vector6d& coulomb);

// What the robot keeps apart from theta's bodies (see consistentParameters).
StandardParameters writtenOffsets(const RobotDescription& nominal);

}  // namespace gsp
