// The hot paths allocate nothing: kinematics, the task-space model, forward
// and inverse dynamics of one stage (reduced and full-coordinate), of the
// coupled and the decoupled dual stage, one controller step of each law, the
// deck's plant, and the measurement path (forward kinematics from the
// encoders, the estimator).
// Every heap allocation of the process is counted while a scope is open
// (allocation_counter.cpp).
#include "allocation_counter.h"
#include "test_robots.h"

#include "gsp/controller.h"
#include "gsp/kkt_check.h"
#include "gsp/sensing.h"
#include "gsp/stage_dynamics.h"

#include <memory>

namespace gsp::test {
namespace {

TEST(AllocationCounter, SeesAnAllocation) {
  AllocationScope scope;
  auto* v = new std::vector<double>(100);
  EXPECT_GE(scope.count(), 1);
  delete v;
}

TEST(HotPaths, AllocateNothing) {
  const StageModel& m = e1500();
  Rng rng(41);
  const Vector6d p = randomPose(m, rng), pd = randomVector6(rng, 0.2), pdd = randomVector6(rng, 1.0);
  const Vector6d U = Vector6d::Constant(800.0);
  auto d = std::make_unique<StageData>();  // the workspaces are made once, outside the scope
  auto full = std::make_unique<StageKktData>();
  StageKinematics k;
  ForwardKinematicsResult fk;
  Vector6d out;
  Vector18d lambda;
  ASSERT_TRUE(inverseKinematics(m, p, pd, k).ok());

  AllocationScope scope;
  EXPECT_TRUE(inverseKinematics(m, p, pd, k).ok());
  EXPECT_TRUE(checkWorkspace(m, p).ok());
  EXPECT_TRUE(forwardKinematics(m, k.lengths, m.home, fk).ok());
  EXPECT_TRUE(computeTaskSpaceModel(m, *d, p, pd).ok());
  EXPECT_TRUE(forwardDynamics(m, *d, p, pd, U, out).ok());
  EXPECT_TRUE(forwardDynamicsKKT(m, *full, p, pd, U, out, Vector6d::Zero(), &lambda).ok());
  EXPECT_TRUE(inverseDynamics(m, *d, p, pd, pdd, out).ok());
  EXPECT_TRUE(jointReactions(m, *full, p, pd, pdd, out, lambda).ok());
  EXPECT_EQ(scope.count(), 0) << "heap allocations in the hot paths";
}

TEST(HotPaths, DualStageAndControllerAllocateNothing) {
  const DualStageModel& m = dual();
  const Vector6d goal = (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished();
  const Vector12d home = dualHome(m, goal);
  Rng rng(42);
  Vector12d pd, pdd;
  pd << randomVector6(rng, 0.1), randomVector6(rng, 0.1);
  pdd << randomVector6(rng, 0.5), randomVector6(rng, 0.5);
  Vector12d U, out;
  U << Vector6d::Constant(900.0), Vector6d::Constant(105.0);
  auto d = std::make_unique<DualStageData>();
  auto full = std::make_unique<DualStageKktData>();
  auto controller = std::make_unique<ControllerData>();
  ASSERT_TRUE(initController(m, *controller, home).ok());
  PlateMeasurement meas;
  meas.p1 = home.head<6>();
  meas.p2_world = goal;
  const PoseMotion ref1 = stillPose(Vector6d(home.head<6>()));

  AllocationScope scope;
  EXPECT_TRUE(coupledForwardDynamics(m, *d, home, pd, U, out).ok());
  EXPECT_TRUE(decoupledForwardDynamics(m, *d, home, pd, U, out).ok());
  EXPECT_TRUE(coupledInverseDynamics(m, *d, home, pd, pdd, out).ok());
  EXPECT_TRUE(decoupledInverseDynamics(m, *d, home, pd, pdd, out).ok());
  EXPECT_TRUE(coupledForwardDynamicsKKT(m, *full, home, pd, U, out).ok());
  for (ControlLaw law : {ControlLaw::paper_pd, ControlLaw::computed_torque}) {
    const ControllerGains g =
        law == ControlLaw::paper_pd ? ControllerGains::paper() : ControllerGains::computedTorque();
    EXPECT_TRUE(controllerStep(m, law, g, *controller, meas, ref1, goal, out).ok());
  }
  EXPECT_EQ(scope.count(), 0) << "heap allocations in the dual-stage and controller hot paths";
}

TEST(HotPaths, TheDeckAndTheMeasurementPathAllocateNothing) {
  const DualStageModel& lab = dual();
  Transform upper_deck;
  upper_deck.t << 0, 0, 10.5;
  const DualStageModel deck = makeDeckModel(m600(), upper_deck);
  const Vector12d home = dualHome(lab, (Vector6d() << 0, 0, 2.403, 0, 0, 0).finished());
  Vector12d deck_p;
  deck_p << Vector6d::Zero(), deck.upper.home;
  Vector12d legs;
  for (int k = 0; k < 2; ++k) {
    StageKinematics kin;
    ASSERT_TRUE(inverseKinematics(k ? lab.upper : lab.lower, home.segment<6>(6 * k), Vector6d::Zero(), kin).ok());
    legs.segment<6>(6 * k) = kin.lengths;
  }
  const SensorModel sensors;
  const core::EstimatorTuning<double> tuning = estimatorTuning(lab, sensors, 1e-3, home);
  core::PlateEstimator<double> estimator;
  auto d = std::make_unique<DualStageData>();
  Vector12d U = Vector12d::Constant(105.0), out, p, pd, pdd;
  const Vector12d seed = home + Vector12d::Constant(1e-4);

  AllocationScope scope;
  EXPECT_TRUE(deckForwardDynamics(deck, *d, deck_p, Vector12d::Zero(), Vector6d::Zero(), U, out).ok());
  EXPECT_TRUE(deckInverseDynamics(deck, *d, deck_p, Vector12d::Zero(), Vector12d::Zero(), out).ok());
  EXPECT_TRUE(platesFromLegs(lab, legs, seed, sensors.kinematics_iterations, p).ok());
  core::startEstimator(tuning, estimator, p);
  core::estimatorStep(tuning, estimator, p);
  core::estimateNow(tuning, estimator, p, pd, pdd);
  EXPECT_EQ(scope.count(), 0) << "heap allocations on the deck's plant or the measurement path";
}

}  // namespace
}  // namespace gsp::test
