// The numerical core shared by the runtime (real = double) and the firmware
// (real = double on a Cortex-M7, float on a Cortex-M4F): fixed-size Eigen
// types on the scalar type, and what the core reports. Everything under
// gsp/core is header-only, with no heap, no exceptions, no strings and no
// virtual calls, so a bare-metal build can compile it.
#pragma once

#include <Eigen/Core>

// Keeps a function out of its callers, so its locals leave the stack before
// theirs go deeper (the firmware's step runs in a small stack).
#define GSP_NOINLINE __attribute__((noinline))

namespace gsp::core {

template <typename real>
using Vec3 = Eigen::Matrix<real, 3, 1>;
template <typename real>
using Vec6 = Eigen::Matrix<real, 6, 1>;
template <typename real>
using Vec12 = Eigen::Matrix<real, 12, 1>;
template <typename real>
using Mat3 = Eigen::Matrix<real, 3, 3>;
template <typename real>
using Mat6 = Eigen::Matrix<real, 6, 6>;
template <typename real>
using Mat12 = Eigen::Matrix<real, 12, 12>;
template <typename real>
using RowMat6 = Eigen::Matrix<real, 6, 6, Eigen::RowMajor>;

// What a call reports, from the kernels' callers up to the app (which words
// it, gsp/status.h) and the firmware's C interface (which maps the code onto
// gsp_status, in one place): the code and the numbers that explain it, no
// text, no allocation.
enum class StatusCode {
  ok,
  not_finite,        // an input or a result is NaN or infinite
  bad_measurement,   // a measured value given to the controller is NaN or infinite
  leg_too_short,     // a leg below its stroke (leg, value, limit)
  leg_too_long,      // a leg above its stroke (leg, value, limit)
  near_singularity,  // cond_2(J_d) over the limit (value, limit)
  no_convergence,    // forward kinematics did not converge (value = residual)
  singular_matrix,   // a linear solve met a singular matrix
  unreachable,       // no real leg configuration reaches the pose (leg when known)
  force_limit,       // a leg's commanded force beyond its limit (leg, value, limit)
};

template <typename real>
struct Status {
  StatusCode code = StatusCode::ok;
  int leg = -1;    // 0-based leg, when the problem is a leg's
  int stage = 0;   // 1 (lower) or 2 (upper) when known
  real value = 0;  // the offending number
  real limit = 0;  // the bound it broke

  bool ok() const { return code == StatusCode::ok; }
  static Status success() { return {}; }
  static Status failure(StatusCode c, int leg = -1, real value = 0, real limit = 0) {
    return {c, leg, 0, value, limit};
  }
  // The same status, said of stage k.
  Status atStage(int k) const {
    Status s = *this;
    s.stage = k;
    return s;
  }
};

}  // namespace gsp::core
