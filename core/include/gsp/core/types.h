// The numerical core shared by the runtime (real = double) and the firmware
// (real = double on a Cortex-M7, float on a Cortex-M4F): fixed-size Eigen
// types on the scalar type, and what the core reports. Everything under
// gsp/core is header-only, with no heap, no exceptions, no strings and no
// virtual calls, so a bare-metal build can compile it.
#pragma once

#include <Eigen/Core>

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

// The runtime maps these onto its Status (bad_measurement and not_finite both
// become StatusCode::not_finite), the firmware onto gsp_status.
enum class Outcome {
  ok,
  bad_measurement,  // a measured value is NaN or infinite
  not_finite,       // an input or a result (the leg forces) is NaN or infinite
  singular_matrix,  // J_d^T is singular
  unreachable,      // the model cannot take the pose (no real leg configuration)
};

}  // namespace gsp::core
