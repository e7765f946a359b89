// Robot data both engines accept. MuJoCo's compiler refuses an inertia tensor
// whose principal moments break the triangle inequality I_a <= I_b + I_c,
// and three of the published tensors do (docs/model.md section 4: the E1500
// plate and piston, the M600 crosses). gsp keeps them as published; for the
// comparison with MuJoCo both engines get this balanced copy instead.
#pragma once

#include "gsp/robot_description.h"

#include <string>
#include <vector>

namespace gsp::peer {

// The tensor with its largest principal moment lowered to just inside the
// sum of the other two (1e-6 relative margin: MuJoCo's check has none and
// diagonalises full tensors in floating point); unchanged when it is physical.
Eigen::Matrix3d balancedInertia(const Eigen::Matrix3d& inertia);

// `r` with every body's tensor balanced; one line per changed body in `changes`
// ("E1500 plate: principal moments 63.384 63.384 135.562 -> ... kg m^2"),
// a body that all six legs share named once.
RobotDescription withBalancedInertia(RobotDescription r, std::vector<std::string>& changes);

}  // namespace gsp::peer
