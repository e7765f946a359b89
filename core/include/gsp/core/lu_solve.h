// One 6 x 6 solve from a PartialPivLU for every caller in the core.
#pragma once

#include "gsp/core/types.h"

#include <Eigen/LU>

namespace gsp::core {

// x = A^-1 b from A's LU, always into a plain 6-vector: Eigen instantiates
// its solve (the permutation and both triangular solves) once per
// destination type, some 600 B of a firmware's .text each, and the core
// solved into three kinds.
template <typename real>
GSP_NOINLINE Vec6<real> luSolve(const Eigen::PartialPivLU<Mat6<real>>& lu, const Vec6<real>& b) {
  return lu.solve(b);
}

}  // namespace gsp::core
