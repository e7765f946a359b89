// Cholesky factor and solve of a small fixed-size symmetric positive definite
// matrix (the 12 x 12 Mbar of the dual stage, the 6 x 6 of one stage).
//
// Why not Eigen::LLT: for fixed sizes below its blocking threshold it still
// runs its dynamic-size unblocked loop and triangular solves (518 ns for
// 12 x 12 with the solve on this project's benchmark machine, against 311 ns
// here), a fifth of the coupled forward dynamics. Rows of L are contiguous
// (row-major) so each inner product is a contiguous dot product; the
// reciprocal pivots are kept so the solve multiplies instead of dividing.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace gsp::core {

template <int N, typename real>
class SmallCholesky {
 public:
  using Matrix = Eigen::Matrix<real, N, N>;
  using Vector = Eigen::Matrix<real, N, 1>;

  // Reads the lower triangle of A. False when A is not numerically positive
  // definite (a pivot <= 0 or NaN); the factor is then unusable.
  bool compute(const Matrix& A) {
    for (int j = 0; j < N; ++j) {
      _Pragma("GCC unroll 12") for (int i = j; i < N; ++i) {
        real s = A(i, j);
        for (int k = 0; k < j; ++k)
          s -= L_(i, k) * L_(j, k);
        if (i == j) {
          if (!(s > 0)) return false;
          L_(j, j) = std::sqrt(s);
          inv_pivot_[j] = real(1) / L_(j, j);
        } else {
          L_(i, j) = s * inv_pivot_[j];
        }
      }
    }
    return true;
  }

  // b <- A^-1 b with the factor of the last successful compute().
  void solveInPlace(Vector& b) const {
    for (int i = 0; i < N; ++i) {
      real s = b[i];
      for (int k = 0; k < i; ++k)
        s -= L_(i, k) * b[k];
      b[i] = s * inv_pivot_[i];
    }
    for (int i = N - 1; i >= 0; --i) {
      b[i] *= inv_pivot_[i];
      for (int k = 0; k < i; ++k)
        b[k] -= L_(i, k) * b[i];
    }
  }

  // The factor's lower triangle (the strict upper part is not written).
  const Eigen::Matrix<real, N, N, Eigen::RowMajor>& matrixL() const { return L_; }

 private:
  Eigen::Matrix<real, N, N, Eigen::RowMajor> L_ = Eigen::Matrix<real, N, N, Eigen::RowMajor>::Zero();
  real inv_pivot_[N] = {};
};

}  // namespace gsp::core
