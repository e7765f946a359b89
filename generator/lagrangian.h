// Equations of motion of a group of bodies over its coordinates (docs/model.md
// section 5): M X'' + h + P with h = C X', derived per body in body-frame
// velocities.
#pragma once

#include "stage_model.h"

#include <vector>

namespace gsp::derive {

using ExMatrix = std::vector<std::vector<ex>>;

struct GroupDynamics {
  std::vector<const Coordinate*> coords;
  ExMatrix M;         // mass matrix, sum of J^T M_body J
  std::vector<ex> h;  // velocity terms, sum of J^T (M_body a_bias + gyroscopic wrench)
  std::vector<ex> P;  // gravity forces: the gradient of V for coordinates
  ex T, V;            // kinetic and potential energy
};

GroupDynamics group_dynamics(const BodyGroup& group);

// C built from the Christoffel symbols of M, so that M' - 2C is skew-symmetric.
// An independent route to h: C X' must equal GroupDynamics::h.
ExMatrix christoffel_coriolis(const GroupDynamics& dyn);

}  // namespace gsp::derive
