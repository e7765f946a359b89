// Dynamics of one stage: the reduced model against the full 24 coordinates,
// forward against inverse dynamics, the KKT path against the reduced path,
// the multipliers' path, energy conservation, and docs/model.md's static forces.
#include "test_robots.h"

#include "gsp/kkt_check.h"
#include "gsp/stage_dynamics.h"

namespace gsp::test {
namespace {

struct Robot : ::testing::TestWithParam<NamedRobot> {
  const StageModel& m() const { return *GetParam().model; }
};

TEST_P(Robot, ReducedModelEqualsTheFullModelProjectedByH) {
  Rng rng(31);
  StageData d;
  for (int n = 0; n < 5; ++n) {
    const Vector6d p = randomPose(m(), rng), pd = randomVector6(rng, 0.3);
    ASSERT_TRUE(computeTaskSpaceModel(m(), d, p, pd).ok());
    StageKinematics k;
    ASSERT_TRUE(inverseKinematics(m(), p, pd, k).ok());
    Vector24d X, Xd, h, P;
    fullCoordinates(k, p, pd, X, Xd);
    Matrix24d M;
    massMatrix(m().param, X, M);
    coriolisForce(m().param, X, Xd, h);
    gravityForce(m().param, X, P);
    Eigen::Matrix<double, 24, 6> H;
    H << k.H, Matrix6d::Identity();
    Vector24d s = Vector24d::Zero();
    s.head<18>() = k.s;
    // Two routes to the same numbers (fused task-space kernel, full-coordinate
    // kernels): rounding only.
    EXPECT_TRUE(CompareMatrices(d.task.Mbar, Matrix6d(H.transpose() * M * H), 1e-10, "Mbar"));
    EXPECT_TRUE(CompareToScale(d.task.Cbar_pd, Vector6d(H.transpose() * (M * s + h)), 1e-11, "Cbar p'"));
    EXPECT_TRUE(CompareToScale(d.task.Pbar, Vector6d(H.transpose() * P), 1e-12, "Pbar"));
    EXPECT_TRUE(CompareMatrices(d.task.Jd, k.Jd, 1e-14, "Jd"));
  }
}

TEST_P(Robot, InverseThenForwardDynamicsReturnsTheAcceleration) {
  Rng rng(32);
  StageModel damped = m();
  damped.leg_damping = 500.0;
  StageData d;
  auto full = std::make_unique<StageKktData>();
  for (int n = 0; n < 10; ++n) {
    const Vector6d p = randomPose(m(), rng), pd = randomVector6(rng, 0.3), pdd = randomVector6(rng, 2.0);
    const Vector6d Q = randomVector6(rng, 50.0);
    Vector6d U, back;
    ASSERT_TRUE(inverseDynamics(damped, d, p, pd, pdd, U, Q).ok());
    ASSERT_TRUE(forwardDynamics(damped, d, p, pd, U, back, Q).ok());
    // Two well-conditioned 6 x 6 solves: ~1e-13 relative.
    EXPECT_TRUE(CompareToScale(back, pdd, 1e-11, "p''"));
  }
}

TEST_P(Robot, KktAndReducedForwardDynamicsAgree) {
  Rng rng(33);
  StageModel damped = m();
  damped.leg_damping = 500.0;
  StageData d;
  auto full = std::make_unique<StageKktData>();
  for (int n = 0; n < 5; ++n) {
    const Vector6d p = randomPose(m(), rng), pd = randomVector6(rng, 0.3);
    const Vector6d U = randomVector6(rng, 2000.0), Q = randomVector6(rng, 50.0);
    Vector6d reduced, kkt;
    ASSERT_TRUE(forwardDynamics(damped, d, p, pd, U, reduced, Q).ok());
    ASSERT_TRUE(forwardDynamicsKKT(damped, *full, p, pd, U, kkt, Q).ok());
    // The 42 x 42 KKT system is less well conditioned than Mbar: 1e-10.
    EXPECT_TRUE(CompareToScale(kkt, reduced, 1e-10, "p''"));
  }
}

TEST_P(Robot, JointReactionsReproduceTheReducedLegForces) {
  Rng rng(34);
  StageData d;
  auto full = std::make_unique<StageKktData>();
  for (int n = 0; n < 5; ++n) {
    const Vector6d p = randomPose(m(), rng), pd = randomVector6(rng, 0.3), pdd = randomVector6(rng, 2.0);
    Vector6d U_reduced, U_full, pdd_kkt;
    Vector18d lambda, lambda_kkt;
    ASSERT_TRUE(inverseDynamics(m(), d, p, pd, pdd, U_reduced).ok());
    ASSERT_TRUE(jointReactions(m(), *full, p, pd, pdd, U_full, lambda).ok());
    EXPECT_TRUE(CompareToScale(U_full, U_reduced, 1e-10, "U"));
    // The same multipliers come out of the KKT forward solve with those forces.
    ASSERT_TRUE(forwardDynamicsKKT(m(), *full, p, pd, U_reduced, pdd_kkt, Vector6d::Zero(), &lambda_kkt).ok());
    EXPECT_TRUE(CompareToScale(lambda_kkt, lambda, 1e-9, "lambda"));
    EXPECT_TRUE(CompareToScale(pdd_kkt, pdd, 1e-9, "p''"));
  }
}

// Static leg forces at the level home pose: docs/model.md section 4's check values
// (given to 6 digits), and the layout's 120-degree symmetry.
TEST(StaticForces, MatchTheCheckValuesWithThreeFoldSymmetry) {
  StageData d;
  Vector6d U;
  ASSERT_TRUE(inverseDynamics(e1500(), d, e1500().home, Vector6d::Zero(), Vector6d::Zero(), U).ok());
  for (int i : {0, 2, 4})
    EXPECT_NEAR(U[i], 727.438, 5e-4) << "E1500 leg " << i + 1;
  for (int i : {1, 3, 5})
    EXPECT_NEAR(U[i], 938.102, 5e-4) << "E1500 leg " << i + 1;
  for (int i : {2, 4})
    EXPECT_NEAR(U[i], U[0], 1e-9 * U[0]);
  ASSERT_TRUE(inverseDynamics(m600(), d, m600().home, Vector6d::Zero(), Vector6d::Zero(), U).ok());
  for (int i = 0; i < kLegs; ++i)
    EXPECT_NEAR(U[i], 105.564, 5e-4) << "M600 leg " << i + 1;
  for (int i = 1; i < kLegs; ++i)
    EXPECT_NEAR(U[i], U[0], 1e-9 * U[0]);
}

// The stage moving freely under gravity with each leg an ideal spring about
// its static load (U = U_static - k (d - d_home)): a conservative system whose
// T + V_gravity + V_spring must stay constant. The energies come from the
// full-coordinate kernel, the motion from the reduced model.
TEST_P(Robot, FreeMotionConservesEnergy) {
  StageData d;
  Vector6d U_static;
  ASSERT_TRUE(inverseDynamics(m(), d, m().home, Vector6d::Zero(), Vector6d::Zero(), U_static).ok());
  StageKinematics k0;
  ASSERT_TRUE(inverseKinematics(m(), m().home, Vector6d::Zero(), k0).ok());
  const Vector6d d_home = k0.lengths;
  // Stiff enough that the pushing legs do not buckle sideways (which a light,
  // top-heavy M600 does with springs 10 times softer).
  const double stiffness = 200.0 * U_static.maxCoeff() / (m().leg_max - m().leg_min);

  const auto leg_forces = [&](const Vector6d& p) {
    StageKinematics k;
    EXPECT_TRUE(inverseKinematics(m(), p, Vector6d::Zero(), k).ok());
    return Vector6d(U_static - stiffness * (k.lengths - d_home));
  };
  const auto energy_at = [&](const Vector6d& p, const Vector6d& pd) {
    StageKinematics k;
    EXPECT_TRUE(inverseKinematics(m(), p, pd, k).ok());
    Vector24d X, Xd;
    fullCoordinates(k, p, pd, X, Xd);
    double T, V;
    energy(m().param, X, Xd, T, V);
    const Vector6d stretch = k.lengths - d_home;
    return T + V + 0.5 * stiffness * stretch.squaredNorm() - U_static.dot(k.lengths);
  };
  const auto rhs = [&](const Vector12d& x) {
    Vector6d pdd;
    EXPECT_TRUE(forwardDynamics(m(), d, x.head<6>(), x.tail<6>(), leg_forces(x.head<6>()), pdd).ok());
    Vector12d dx;
    dx << x.tail<6>(), pdd;
    return dx;
  };

  Vector12d x;
  x << m().home, (Vector6d() << 0.05, -0.04, 0.03, 0.04, -0.05, 0.06).finished();
  const double E0 = energy_at(x.head<6>(), x.tail<6>());
  const double dt = 2e-4;
  double worst = 0, kinetic_scale = 0;
  for (int step = 0; step < 50000; ++step) {  // 10 s, fixed-step RK4
    const Vector12d k1 = rhs(x), k2 = rhs(x + 0.5 * dt * k1), k3 = rhs(x + 0.5 * dt * k2), k4 = rhs(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (step % 100 == 0) {
      worst = std::max(worst, std::abs(energy_at(x.head<6>(), x.tail<6>()) - E0));
      kinetic_scale =
          std::max(kinetic_scale, energy_at(x.head<6>(), x.tail<6>()) - energy_at(x.head<6>(), Vector6d::Zero()));
    }
  }
  ASSERT_GT(kinetic_scale, 1e-3) << "the stage should have moved";
  // RK4 at 0.2 ms on oscillations of ~0.1 s period loses ~(w dt)^6 / 72 of
  // the energy per step, ~1e-9 over the run; rounding adds ~1e-12 of |E|.
  EXPECT_LT(worst, 1e-8 * kinetic_scale + 1e-12 * std::abs(E0)) << "energy drift (J) over 10 s, E0 = " << E0;
  std::cout << "[ info ] " << GetParam().name << ": energy drift " << worst << " J over 10 s, kinetic energy up to "
            << kinetic_scale << " J\n";
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Robot, ::testing::ValuesIn(bothRobots()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace gsp::test
