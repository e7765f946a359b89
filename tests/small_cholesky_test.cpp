// The core's fixed-size Cholesky (gsp/core/small_cholesky.h) against
// Eigen's LLT on random well- and ill-conditioned SPD matrices, and its
// refusal of what is not positive definite.
#include "test_robots.h"

#include "gsp/core/small_cholesky.h"

#include <Eigen/Cholesky>

#include <limits>

namespace gsp::test {
namespace {

template <int N>
Eigen::Matrix<double, N, N> randomSpd(Rng& rng, double spread) {
  const Eigen::Matrix<double, N, N> R = Eigen::Matrix<double, N, N>::NullaryExpr([&] { return uniform(rng, -1, 1); });
  Eigen::Matrix<double, N, 1> scale;
  for (int k = 0; k < N; ++k)
    scale[k] = std::pow(spread, -uniform(rng, 0, 1));
  return scale.asDiagonal() * (R * R.transpose() + 0.1 * Eigen::Matrix<double, N, N>::Identity()) * scale.asDiagonal();
}

template <int N>
void expectEqualToEigen(double spread, double tol) {
  Rng rng(3 + N);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Matrix<double, N, N> A = randomSpd<N>(rng, spread);
    const Eigen::Matrix<double, N, 1> b = Eigen::Matrix<double, N, 1>::NullaryExpr([&] { return uniform(rng, -1, 1); });
    core::SmallCholesky<N, double> small;
    ASSERT_TRUE(small.compute(A));
    Eigen::Matrix<double, N, 1> x = b;
    small.solveInPlace(x);
    const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(A);
    const Eigen::Matrix<double, N, N> L = small.matrixL().template triangularView<Eigen::Lower>();
    EXPECT_TRUE(CompareMatrices(L, Eigen::Matrix<double, N, N>(llt.matrixL()), tol * L.norm()));
    // The residual, independent of either factor.
    EXPECT_LE((A * x - b).norm(), tol * A.norm() * x.norm());
    EXPECT_TRUE(CompareMatrices(x, llt.solve(b), tol * x.norm() * 1e3));
  }
}

TEST(SmallCholesky, EqualsEigensLltAt6) { expectEqualToEigen<6>(10, 1e-14); }
TEST(SmallCholesky, EqualsEigensLltAt12) { expectEqualToEigen<12>(10, 1e-14); }
TEST(SmallCholesky, EqualsEigensLltAt12IllConditioned) { expectEqualToEigen<12>(1e4, 1e-13); }

TEST(SmallCholesky, RefusesWhatIsNotPositiveDefinite) {
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Identity();
  core::SmallCholesky<12, double> c;
  EXPECT_TRUE(c.compute(A));
  A(7, 7) = 0;
  EXPECT_FALSE(c.compute(A));
  A(7, 7) = -1;
  EXPECT_FALSE(c.compute(A));
  A(7, 7) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(c.compute(A));
  A = Eigen::Matrix<double, 12, 12>::Identity();
  A(3, 2) = A(2, 3) = 1;  // a rank-deficient 2 x 2 block
  EXPECT_FALSE(c.compute(A));
}

}  // namespace
}  // namespace gsp::test
