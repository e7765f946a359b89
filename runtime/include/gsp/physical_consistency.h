// From identified base parameters back to a robot (docs/model.md section
// 13): standard parameters that reproduce them and that real bodies can
// have. A body's ten parameters (m, h = m c, I about its frame's origin)
// are those of a non-negative mass density exactly when its pseudo-inertia
//   J = [ tr(I)/2 1 - I , h ; h^T , m ]
// is positive semidefinite (Wensing, Kim and Slotine 2017): that holds the
// mass positive, the inertia about the centre of mass positive definite and
// within the triangle inequality. So each body is written as J = L L^T (L
// lower triangular: every value of L a real body) and the drives' terms as
// squares, and L is fitted (NLopt's L-BFGS, analytic gradient) to the base
// parameters in the metric of their inverse covariance, with the nominal
// robot as a prior (each standard parameter within a quarter of its body's
// size of it) for what the base parameters leave free or hardly determine.
// The robot written is therefore always physical; where no physical robot meets the
// estimates (an unexcited parameter estimated below zero, or base
// parameters no real bodies have, as the paper's E1500 plate's), the base
// parameters it misses by more than twice their deviation are named.
#pragma once

#include "gsp/regressor.h"
#include "gsp/robot_description.h"

#include <string>
#include <vector>

namespace gsp {

// J of ten parameters in the kernel layout's order (m, h, Ixx, Iyy, Izz, Ixy, Ixz, Iyz).
Eigen::Matrix4d pseudoInertia(const double* v);

struct ConsistentParameters {
  StandardParameters theta;  // every body physical, the drives' terms >= 0
  int iterations = 0;        // the fit's evaluations
  double misfit = 0;         // r^T C^-1 r per base parameter (about 1 when the estimates are physical)
  // The largest |beta(theta) - beta| over |beta| (over the body's scale,
  // its mass in kg, kg m or kg m^2, where beta is about zero).
  double base_mismatch = 0;
  // "plate I_zz (kg m^2) (base parameter 98): 130.1 written against 135.6
  // identified (2.1 sigma)", one per base parameter missed by more than its
  // deviation (or 1e-9 relative without deviations); empty when all are met.
  std::vector<std::string> unmet;
};

// `nominal` in the robot's standard parameters; `offsets` what the written
// robot keeps apart from each body (the top cross fixed to each piston: its
// written piston is theta minus it), so that the bodies written are the
// ones held physical; `covariance` the estimates' (its leading block for
// beta), or null for base parameters known exactly.
ConsistentParameters consistentParameters(const StandardParameters& nominal, const StandardParameters& offsets,
                                          const BaseParameters& basis, const Eigen::VectorXd& beta,
                                          const Eigen::MatrixXd* covariance = nullptr);

// The robot `nominal` with its bodies and drives from theta (the top
// cross and the payload as `nominal` has them: theta's piston and plate
// hold them too), each leg's Coulomb force and, when given, its Stribeck
// rise (the breakaway over the Coulomb force; null: the nominal's); the
// screw lead, the Stribeck speed and the force loop stay as `nominal`
// states them.
RobotDescription robotWithParameters(const RobotDescription& nominal, const StandardParameters& theta,
                                     const Vector6d& coulomb, const Vector6d* stribeck_rise = nullptr);

// The top cross a robot written from theta keeps: the nominal one, its
// two smaller principal moments raised to meet the triangle inequality
// where they break it (the M600's: theta's piston holds the sum, so this
// moves nothing the dynamics see).
BodyInertia physicalTopCross(const BodyInertia& b);

// What the robot keeps apart from theta's bodies (see consistentParameters).
StandardParameters writtenOffsets(const RobotDescription& nominal);

}  // namespace gsp
