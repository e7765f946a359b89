// The dual stage: the coupled reduced model against the 84 x 84 KKT system,
// forward against inverse dynamics, the coupling physics (the M600's weight
// and inertia in the E1500's legs), the still-base limit, and energy.
#include "test_robots.h"

#include "gsp/dual_stage.h"
#include "gsp/kkt_check.h"

namespace gsp::test {
namespace {

const Vector6d kGoal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();

Vector12d randomDualPose(Rng& rng) {
  Vector12d p = dualHome(dual(), kGoal);
  p.head<6>() += randomVector6(rng, 0.08);
  p.tail<6>() += randomVector6(rng, 0.04);
  return p;
}

Vector12d randomVector12(Rng& rng, double scale) {
  Vector12d v;
  v << randomVector6(rng, scale), randomVector6(rng, scale);
  return v;
}

double stage2_mass(const StageModel& m) {
  double total = m.robot.plate.mass + m.robot.payload.mass;
  for (const LegBodies& l : m.robot.legs)
    total += l.base_cross.mass + l.cylinder.mass + l.piston.mass + l.top_cross.mass;
  return total;
}

TEST(DualStage, HomePutsPlateTwoAtTheGoalWithBothStagesLevel) {
  const Vector12d home = dualHome(dual(), kGoal);
  EXPECT_NEAR(home[2], 2.403 - 0.622366, 5e-7);  // docs/model.md section 8: z1 = 1.780634 m
  EXPECT_NEAR(home[8], 0.622366, 5e-7);
  EXPECT_LT(home.segment<2>(0).norm() + home.segment<3>(3).norm(), 1e-15);
}

TEST(DualStage, CoupledReducedModelAgreesWithTheKktSystem) {
  Rng rng(51);
  auto d = std::make_unique<DualStageData>();
  DualStageModel damped = dual();
  damped.lower.leg_damping = 300;
  damped.upper.leg_damping = 40;
  auto full = std::make_unique<DualStageKktData>();
  for (int n = 0; n < 5; ++n) {
    const Vector12d p = randomDualPose(rng), pd = randomVector12(rng, 0.3);
    Vector12d U;
    U << randomVector6(rng, 1500) + Vector6d::Constant(900), randomVector6(rng, 150) + Vector6d::Constant(100);
    Vector12d reduced, kkt;
    ASSERT_TRUE(coupledForwardDynamics(damped, *d, p, pd, U, reduced).ok());
    ASSERT_TRUE(coupledForwardDynamicsKKT(damped, *full, p, pd, U, kkt).ok());
    // Two derivations of stage 2 on a moving base (base twist, base-pose
    // coordinates) and two solves (12 x 12, 84 x 84): rounding only.
    EXPECT_TRUE(CompareToScale(kkt, reduced, 1e-9, "p''"));
  }
}

TEST(DualStage, InverseThenForwardDynamicsReturnsTheAcceleration) {
  Rng rng(52);
  auto d = std::make_unique<DualStageData>();
  for (int n = 0; n < 5; ++n) {
    const Vector12d p = randomDualPose(rng), pd = randomVector12(rng, 0.3), pdd = randomVector12(rng, 2.0);
    Vector12d U, back;
    ASSERT_TRUE(coupledInverseDynamics(dual(), *d, p, pd, pdd, U).ok());
    ASSERT_TRUE(coupledForwardDynamics(dual(), *d, p, pd, U, back).ok());
    EXPECT_TRUE(CompareToScale(back, pdd, 1e-11, "coupled p''"));
    ASSERT_TRUE(decoupledInverseDynamics(dual(), *d, p, pd, pdd, U).ok());
    ASSERT_TRUE(decoupledForwardDynamics(dual(), *d, p, pd, U, back).ok());
    EXPECT_TRUE(CompareToScale(back, pdd, 1e-11, "decoupled p''"));
  }
}

// docs/model.md section 8: at the scenario's home the coupled static E1500 forces
// are about 924 N and 1137 N, the decoupled ones about 709 N and 923 N.
TEST(DualStage, StaticLegForcesAtTheScenarioHome) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d home = dualHome(dual(), kGoal), zero = Vector12d::Zero();
  Vector12d coupled, decoupled;
  ASSERT_TRUE(coupledInverseDynamics(dual(), *d, home, zero, zero, coupled).ok());
  ASSERT_TRUE(decoupledInverseDynamics(dual(), *d, home, zero, zero, decoupled).ok());
  std::cout << "[ info ] coupled   U = " << coupled.transpose() << "\n[ info ] decoupled U = " << decoupled.transpose()
            << "\n";
  // "About" in docs/model.md: three significant digits.
  EXPECT_NEAR(coupled[0], 924, 1.0);
  EXPECT_NEAR(coupled[1], 1137, 1.0);
  EXPECT_NEAR(decoupled[0], 709, 1.0);
  EXPECT_NEAR(decoupled[1], 923, 1.0);
  for (int i = 6; i < 12; ++i)
    EXPECT_NEAR(coupled[i], 105.564, 5e-4);
  EXPECT_TRUE(CompareMatrices(coupled.tail<6>(), decoupled.tail<6>(), 1e-12, "M600 static forces"));
}

// The M600 weighs on plate 1 and resists its acceleration: with stage 2 held
// still relative to plate 1, the E1500's legs carry an extra vertical force
// m2 (g + a_z), m2 the whole M600's mass.
TEST(DualStage, TheUpperStagesWeightAndInertiaLoadTheLowerStage) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d home = dualHome(dual(), kGoal), zero = Vector12d::Zero();
  const double m2 = stage2_mass(m600());
  for (double az : {0.0, 1.5, -2.0}) {
    Vector12d pdd = zero;
    pdd[2] = az;
    Vector12d Uc, Ud;
    ASSERT_TRUE(coupledInverseDynamics(dual(), *d, home, zero, pdd, Uc).ok());
    ASSERT_TRUE(decoupledInverseDynamics(dual(), *d, home, zero, pdd, Ud).ok());
    ASSERT_TRUE(computeCoupledModel(dual(), *d, home, zero).ok());
    const Vector6d extra = d->model.Jd1.transpose() * (Uc.head<6>() - Ud.head<6>());
    EXPECT_NEAR(extra[2], m2 * (9.81 + az), 1e-9 * m2 * 10) << "a_z = " << az;
    EXPECT_NEAR(extra.head<2>().norm(), 0.0, 1e-9);
  }
}

// A still, level base: stage 2's rows of the coupled model are the
// single-stage model, whatever plate 1's pose.
TEST(DualStage, StillBaseGivesTheSingleStageModel) {
  Rng rng(53);
  auto d = std::make_unique<DualStageData>();
  StageData single;
  for (int n = 0; n < 3; ++n) {
    Vector12d p = randomDualPose(rng), pd = randomVector12(rng, 0.3), pdd = randomVector12(rng, 1.0);
    pd.head<6>().setZero();
    pdd.head<6>().setZero();
    Vector12d U;
    ASSERT_TRUE(coupledInverseDynamics(dual(), *d, p, pd, pdd, U).ok());
    StageModel upper = dual().upper;
    setBaseGravity(upper.param,
                   rotationXYZ(Eigen::Vector3d(p.segment<3>(3))).transpose() * Eigen::Vector3d(0, 0, -9.81));
    Vector6d U2;
    ASSERT_TRUE(inverseDynamics(upper, single, p.tail<6>(), pd.tail<6>(), pdd.tail<6>(), U2).ok());
    EXPECT_TRUE(CompareToScale(U.tail<6>(), U2, 1e-11, "U2"));
  }
}

// Both stages moving freely with springy legs: T + V of the coupled system
// (from the full-coordinate energy kernels) is conserved by the reduced model.
TEST(DualStage, CoupledFreeMotionConservesEnergy) {
  auto d = std::make_unique<DualStageData>();
  const Vector12d home = dualHome(dual(), kGoal), zero = Vector12d::Zero();
  Vector12d U_static;
  ASSERT_TRUE(coupledInverseDynamics(dual(), *d, home, zero, zero, U_static).ok());
  StageKinematics k1, k2;
  ASSERT_TRUE(inverseKinematics(dual().lower, home.head<6>(), Vector6d::Zero(), k1).ok());
  ASSERT_TRUE(inverseKinematics(dual().upper, home.tail<6>(), Vector6d::Zero(), k2).ok());
  Vector12d d_home;
  d_home << k1.lengths, k2.lengths;
  Vector12d stiffness;
  stiffness << Vector6d::Constant(200 * U_static.head<6>().maxCoeff() / 0.95),
      Vector6d::Constant(200 * U_static.tail<6>().maxCoeff() / 0.35);

  const auto lengths = [&](const Vector12d& p, const Vector12d& pd, StageKinematics& a, StageKinematics& b) {
    EXPECT_TRUE(inverseKinematics(dual().lower, p.head<6>(), pd.head<6>(), a).ok());
    EXPECT_TRUE(inverseKinematics(dual().upper, p.tail<6>(), pd.tail<6>(), b).ok());
    Vector12d l;
    l << a.lengths, b.lengths;
    return l;
  };
  const auto energy_at = [&](const Vector12d& p, const Vector12d& pd) {
    StageKinematics a, b;
    const Vector12d l = lengths(p, pd, a, b);
    Vector24d X1, X1d, X2, X2d;
    fullCoordinates(a, p.head<6>(), pd.head<6>(), X1, X1d);
    fullCoordinates(b, p.tail<6>(), pd.tail<6>(), X2, X2d);
    Vector30d x2, x2d;
    x2 << p.head<6>(), X2;
    x2d << pd.head<6>(), X2d;
    double T1, V1, T2, V2;
    energy(dual().lower.param, X1, X1d, T1, V1);
    movingEnergy(dual().upper.param, x2, x2d, T2, V2);
    const Vector12d stretch = l - d_home;
    return T1 + V1 + T2 + V2 + 0.5 * stretch.dot(stiffness.cwiseProduct(stretch)) - U_static.dot(l);
  };
  const auto rhs = [&](const Eigen::Matrix<double, 24, 1>& x) {
    StageKinematics a, b;
    const Vector12d U = U_static - stiffness.cwiseProduct(lengths(x.head<12>(), zero, a, b) - d_home);
    Vector12d pdd;
    EXPECT_TRUE(coupledForwardDynamics(dual(), *d, x.head<12>(), x.tail<12>(), U, pdd).ok());
    Eigen::Matrix<double, 24, 1> dx;
    dx << x.tail<12>(), pdd;
    return dx;
  };
  Eigen::Matrix<double, 24, 1> x;
  Vector12d v0;
  v0 << 0.03, -0.02, 0.02, 0.02, -0.03, 0.03, -0.02, 0.03, 0.01, 0.03, 0.02, -0.02;
  x << home, v0;
  const double E0 = energy_at(x.head<12>(), x.tail<12>());
  double worst = 0, exchanged = 0;
  const double dt = 1e-4;
  for (int step = 0; step < 20000; ++step) {  // 2 s
    const auto k1 = rhs(x), k2 = rhs(x + 0.5 * dt * k1), k3 = rhs(x + 0.5 * dt * k2), k4 = rhs(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (step % 200 == 0) {
      worst = std::max(worst, std::abs(energy_at(x.head<12>(), x.tail<12>()) - E0));
      exchanged = std::max(exchanged, energy_at(x.head<12>(), x.tail<12>()) - energy_at(x.head<12>(), zero));
    }
  }
  ASSERT_GT(exchanged, 1e-3);
  std::cout << "[ info ] coupled energy drift " << worst << " J over 2 s, kinetic energy up to " << exchanged << " J\n";
  // RK4 at 0.1 ms: ~1e-9 of the exchanged energy; rounding ~1e-12 of |E|.
  EXPECT_LT(worst, 1e-8 * exchanged + 1e-12 * std::abs(E0));
}

}  // namespace
}  // namespace gsp::test
