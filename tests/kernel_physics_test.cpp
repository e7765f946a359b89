// The fixed-base kernels against finite differences of one another: G from f,
// gamma from G, M from T, h from Lagrange's equations on T, P from V, and the
// structure of M and C (docs/model.md section 5).
#include "test_robots.h"

#include <Eigen/Eigenvalues>

namespace gsp::test {
namespace {

struct Robot : ::testing::TestWithParam<NamedRobot> {
  const StageModel& m() const { return *GetParam().model; }
  const StageParameters& param() const { return m().param; }
};

double kinetic(const StageParameters& p, const Vector24d& X, const Vector24d& Xd) {
  double T, V;
  energy(p, X, Xd, T, V);
  return T;
}

double potential(const StageParameters& p, const Vector24d& X) {
  double T, V;
  energy(p, X, Vector24d::Zero(), T, V);
  return V;
}

Vector24d unit(int k) { return Vector24d::Unit(k); }

constexpr int kStates = 4;

TEST_P(Robot, ConstraintJacobianMatchesCentralDifferencesOfConstraints) {
  Rng rng(1);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng);
    Matrix18x24d G, G_fd;
    constraintJacobian(param(), X, G);
    const double h = 1e-6;
    for (int k = 0; k < 24; ++k) {
      Vector18d fp, fm;
      constraints(param(), X + h * unit(k), fp);
      constraints(param(), X - h * unit(k), fm);
      G_fd.col(k) = (fp - fm) / (2 * h);
    }
    // Central differences: truncation ~h^2 |f'''| ~ 1e-12, rounding ~eps |f| / h ~ 1e-10.
    EXPECT_TRUE(CompareToScale(G, G_fd, 1e-8, "G"));
  }
}

TEST_P(Robot, GammaMatchesDifferencesOfGXdotAlongAPath) {
  Rng rng(2);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng), Xd = randomRates(rng);
    // Along X(t) = X + t Xd (so X'' = 0): gamma = -d/dt (G(X(t)) Xd).
    const double h = 1e-5;
    Matrix18x24d Gp, Gm;
    constraintJacobian(param(), X + h * Xd, Gp);
    constraintJacobian(param(), X - h * Xd, Gm);
    const Vector18d gamma_fd = -(Gp - Gm) * Xd / (2 * h);
    Vector18d gamma;
    constraintBias(param(), X, Xd, gamma);
    EXPECT_TRUE(CompareToScale(gamma, gamma_fd, 1e-8, "gamma"));
  }
}

TEST_P(Robot, MassMatrixIsTheHessianOfKineticEnergyInTheRates) {
  Rng rng(3);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng), Xd = randomRates(rng);
    Matrix24d M, M_fd;
    massMatrix(param(), X, M);
    // T is exactly quadratic in X', so a unit step leaves only rounding (~1e-13 |T|).
    for (int j = 0; j < 24; ++j)
      for (int k = 0; k < 24; ++k) {
        const Vector24d a = unit(j), b = unit(k);
        M_fd(j, k) = (kinetic(param(), X, Xd + a + b) - kinetic(param(), X, Xd + a - b) -
                      kinetic(param(), X, Xd - a + b) + kinetic(param(), X, Xd - a - b)) /
                     4;
      }
    EXPECT_TRUE(CompareMatrices(M, M_fd, 1e-9, "M"));
  }
}

TEST_P(Robot, MassMatrixIsSymmetricPositiveDefinite) {
  Rng rng(4);
  for (int s = 0; s < kStates; ++s) {
    Matrix24d M;
    massMatrix(param(), randomCoordinates(m(), rng), M);
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix24d> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Robot, VelocityTermsSatisfyLagrangesEquationsOnKineticEnergy) {
  Rng rng(5);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng), Xd = randomRates(rng);
    // h_j = d/dt (dT/dX'_j) - dT/dX_j along X(t) = X + t X', X'' = 0.
    const auto dT_dXd = [&](const Vector24d& Xs, int j) {  // exact: T is quadratic in X'
      return (kinetic(param(), Xs, Xd + unit(j)) - kinetic(param(), Xs, Xd - unit(j))) / 2;
    };
    const double h = 1e-5;
    Vector24d h_fd;
    for (int j = 0; j < 24; ++j) {
      const double ddt = (dT_dXd(X + h * Xd, j) - dT_dXd(X - h * Xd, j)) / (2 * h);
      const double dX = (kinetic(param(), X + h * unit(j), Xd) - kinetic(param(), X - h * unit(j), Xd)) / (2 * h);
      h_fd[j] = ddt - dX;
    }
    Vector24d hv;
    coriolisForce(param(), X, Xd, hv);
    // Central differences of T (~1e2 J): rounding ~eps |T| / h ~ 1e-9, truncation ~h^2 |T'''| ~ 1e-8.
    EXPECT_TRUE(CompareToScale(hv, h_fd, 1e-7, "h"));
  }
}

TEST_P(Robot, VelocityTermsEqualChristoffelCTimesRates) {
  Rng rng(6);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng), Xd = randomRates(rng);
    Matrix24d C;
    Vector24d hv;
    coriolisMatrix(param(), X, Xd, C);
    coriolisForce(param(), X, Xd, hv);
    // Two derivations (Kane's body-frame form, Christoffel symbols of M) agree to rounding.
    EXPECT_TRUE(CompareMatrices(hv, C * Xd, 1e-11, "h vs C X'"));
  }
}

TEST_P(Robot, GravityIsTheGradientOfPotentialEnergy) {
  Rng rng(7);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng);
    Vector24d P, P_fd;
    gravityForce(param(), X, P);
    const double h = 1e-5;
    for (int j = 0; j < 24; ++j)
      P_fd[j] = (potential(param(), X + h * unit(j)) - potential(param(), X - h * unit(j))) / (2 * h);
    // V ~ 2e4 J: rounding ~eps |V| / h ~ 5e-7 and truncation ~h^2 |V'''| ~ 1e-6, on entries up to ~1e4 N.
    EXPECT_TRUE(CompareToScale(P, P_fd, 1e-8, "P"));
  }
}

TEST_P(Robot, MdotMinusTwoCIsSkewSymmetric) {
  Rng rng(8);
  for (int s = 0; s < kStates; ++s) {
    const Vector24d X = randomCoordinates(m(), rng), Xd = randomRates(rng);
    const double h = 1e-6;
    Matrix24d Mp, Mm, C;
    massMatrix(param(), X + h * Xd, Mp);
    massMatrix(param(), X - h * Xd, Mm);
    coriolisMatrix(param(), X, Xd, C);
    const Matrix24d Mdot = (Mp - Mm) / (2 * h);
    const Matrix24d N = Mdot - 2 * C;
    // Central differences of M (~1e3): ~1e-7 absolute; compared to |M'|.
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-7 * (1 + Mdot.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Robot, ::testing::ValuesIn(bothRobots()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace gsp::test
